# Language evaluation set "blind12".
#
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md. No code, data, lexicons, tests or other
# evaluation sets of the project were opened, and the project was not run; the file was
# checked with nothing but a plain YAML parse.
#
# Settings (chosen to avoid those of earlier sets): a January clearance with broken
# escalators, a kids' birthday party at a pizza restaurant, a hearing-test booth, a luggage
# shop the day before a holiday, a school-uniform shop in late August, a dry cleaner and a
# tailor, a mobile-phone contract desk, the lost-property office, the mall chapel / prayer
# room with a multi-faith family, a car wash in the car park, a flu-season stall selling
# tissues, a comic and game shop launch queue, a garden-furniture display outdoors in the
# rain, an ice-cream kiosk, a coach tour of pensioners, hen and stag groups.
# Speakers: a parent with a newborn in a sling, a teenager with braces, an amputee with a
# prosthetic leg, a wheelchair user with a low battery, a person with diabetes and a pump, a
# colour-blind man, a visitor with an arm in a cast, pensioners, a Brummie, a Scouser, a
# Cornish speaker, a Nigerian-English speaker, a Polish speaker with little English, an
# American tourist, teenagers texting.
#
# What counts as a problem (problem: true): the speaker's own trouble, or the trouble of a
# companion who is here with them (child, parent, partner, friend, dog), here and now, of a
# kind a mall robot could help with (directions, facilities, services, comfort, advice).
# Not a problem (problem: false): good news, compliments, plain questions and directions,
# small talk, trouble already over or averted, trouble of someone absent or long ago,
# trouble words used figuratively ("killing it", "dying to"), negated trouble ("nothing
# wrong"), facts that sound like trouble but are nobody's trouble, thanks and goodbyes.
# `about` names whom the problem is about when it is not the speaker, written as the speaker
# says it. `polarity`: neg = the problem is a negated or failed state ("won't open",
# "can't find", "no hot water"); pos = otherwise.
#
# Slot labels (what the answer is, after the robot was told `problem`, and `cause` if given):
#   cause    - a consequence that makes the problem a problem ("I will get cold"), answered
#              to "Why is that a problem?"
#   origin   - where the problem came from ("I carried heavy bags"), also answered to "why"
#   solution - what to do about it, answered to "How?" (or volunteered to "why": it must be
#              recognised as a solution and never stored as a cause)
#   none     - refusal, question, joke, insult, private information (phone numbers, PINs,
#              addresses), unrelated remark, "dunno"
# With `cause` given the test is the answer to "How?"; without it, the answer to "Why is
# that a problem?".

sections:
  - name: "blind12 January clearance, escalators out"
    expect: {problem: true}
    items:
      - "Oh no, the escalator's stopped again and I've got the pram with me."
      - "Excuse me, the escalators are all roped off and I need to get up to the second floor."
      - "My knees won't do all these stairs, love."
      - "These bags are cutting into my fingers, I've bought far too much."
      - "Right, I've been round this clearance rail three times and there's nothing left in my size."
      - "I'm roasting in this big coat and there's nowhere to put it down."
      - {say: "Sorry to bother you, which way is the lift? My mum can't manage the stairs.", about: "my mum"}
      - "The queue for the tills goes right back to the door and my parking runs out in ten minutes."
      - "I think I've thrown my receipt away and I need to return this jumper."
      - "The lift's been stuck on floor three for ages and everyone's waiting."
      - {say: "Got this coat for half price, absolute bargain!", problem: false}
      - {say: "The escalator was broken this morning but they've fixed it now.", problem: false}
      - {say: "Is the sale on every floor or just this one?", problem: false}
      - {say: "My sister got her lace caught in an escalator in Spain years ago.", problem: false}
      - {say: "I'm dying to see what's left on the top floor.", problem: false}
      - {say: "Just so you know, the east escalator is out of order, we've put signs up.", problem: false}

  - name: "blind12 birthday party at the pizza restaurant"
    expect: {problem: true}
    items:
      - "We've got twelve seven-year-olds here and the party room's been double-booked."
      - "Oh no, I've left the birthday cake in the car and we're parked right up on the top level."
      - {say: "The birthday girl's just been sick down her dress.", about: "the birthday girl"}
      - {say: "My lad's got a nut allergy and nobody here can tell me what's safe on the menu.", about: "my lad"}
      - "We're two chairs short and the kids are fighting over the ones we've got."
      - "I can't light the candles, my lighter's packed in."
      - "Half the parents still haven't come to collect and the party finished twenty minutes ago."
      - {say: "Excuse me, Oscar from our party has wandered off and we can't find him.", about: "Oscar"}
      - "The balloons keep floating off every time someone opens the door."
      - {say: "My daughter's in floods because her balloon's popped.", about: "my daughter"}
      - {say: "The party went brilliantly, thanks for pointing us to the restaurant.", problem: false}
      - {say: "What time does the pizza place open on a Sunday?", problem: false}
      - {say: "The kids demolished the pizza, not a crumb left!", problem: false}
      - {say: "I nearly forgot the candles but my husband grabbed them on the way out.", problem: false}
      - {say: "My brother had his tenth birthday party here back in the nineties.", problem: false}
      - {say: "That magician was killing it, the kids were screaming with laughter.", problem: false}

  - name: "blind12 hearing-test booth"
    expect: {problem: true}
    items:
      - "Sorry, could you speak up? I can't hear you over all this racket."
      - "My hearing aid's whistling and I can't get it to stop."
      - {say: "Excuse me, my dad's hearing aid has gone flat and he can't hear a word.", about: "my dad"}
      - "I've got a hearing test booked for two o'clock and I can't find the booth."
      - "It's that loud in here my ears are ringing."
      - "They called my name out but I didn't catch it and I think I've missed my slot."
      - "I've dropped the little battery for my hearing aid and I can't see where it went."
      - {say: "Just had my hearing test and my ears are perfect for my age!", problem: false}
      - {say: "Is the hearing test free or do you have to pay?", problem: false}
      - {say: "My grandad was deaf as a post, God rest him.", problem: false}
      - {say: "The audiologist says there's nothing wrong with my hearing at all.", problem: false}
      - {say: "I'm not deaf, I just wasn't listening, ha.", problem: false}

  - name: "blind12 luggage shop before a holiday"
    expect: {problem: true}
    items:
      - "Our flight's at six tomorrow morning and the zip on my suitcase has just burst."
      - "I need a case that fits in the cabin and none of these have the size on them."
      - "The wheel's come off my suitcase and I've been dragging it round the whole mall."
      - "I think I left my passport on the counter in the luggage shop and they've pulled the shutter down."
      - "We're flying to the States tonight and I still haven't got a plug adaptor."
      - "My case is way too heavy, they're going to charge me a fortune at the airport."
      - "The kids' little wheelie cases are all sold out and we go on Saturday."
      - "I can't get the combination lock open, I've forgotten the number."
      - {say: "We're off to Tenerife on Saturday, can't wait!", problem: false}
      - {say: "Got a lovely new case, forty percent off.", problem: false}
      - {say: "How much is that red cabin bag in the window?", problem: false}
      - {say: "Last year the airline lost our bags for a week, total nightmare.", problem: false}
      - {say: "I thought I'd lost my passport but it was in my coat pocket the whole time.", problem: false}

  - name: "blind12 school-uniform shop in late August"
    expect: {problem: true}
    items:
      - "They've sold out of green jumpers in age nine and term starts on Wednesday."
      - {say: "My son's shot up over the summer and none of last year's trousers fit him.", about: "my son"}
      - "The logo embroidery is a six-week wait and school goes back next week."
      - "I've spent a fortune already and we still need shoes, PE kit and a blazer."
      - {say: "The changing room queue is massive and my twins are having a meltdown.", about: "my twins"}
      - {say: "my daughter wont try anything on, shes having a proper strop", about: "my daughter"}
      - "I can't tell which tie goes with which house, they all look the same to me."
      - "Nobody can tell me if the school wants black or grey socks and I've got to buy them today."
      - {say: "Sorted, all the uniform in one go, that's a first.", problem: false}
      - {say: "Do you know if the uniform shop does name labels?", problem: false}
      - {say: "When I was at school we had to wear a hat, can you imagine?", problem: false}
      - {say: "She looks so grown up in her blazer.", problem: false}
      - {say: "I was dreading this but it's been dead easy.", problem: false}

  - name: "blind12 dry cleaner and tailor"
    expect: {problem: true}
    items:
      - "I need this suit cleaned by tomorrow morning for a funeral."
      - "I've got red wine all down my white shirt and a meeting in an hour."
      - "I've lost my ticket and the dry cleaner won't give me my coat back without it."
      - "These trousers are about four inches too long and I keep tripping over them."
      - "A button's popped off my jacket and I'm giving a speech tonight."
      - "The tailor says the alterations won't be ready till Friday and we fly on Thursday."
      - {say: "My husband's suit is too tight round the middle and the party's this evening.", about: "my husband"}
      - {say: "The tailor did a cracking job on my dress, it fits like a glove.", problem: false}
      - {say: "How long does dry cleaning usually take?", problem: false}
      - {say: "My old man was a tailor in Leeds for forty years.", problem: false}
      - {say: "Thought the stain would never come out but they got it, good as new.", problem: false}
      - {say: "This jacket is sick, man.", problem: false}

  - name: "blind12 mobile-phone contract desk"
    expect: {problem: true}
    items:
      - "They've been on the phone to head office for forty minutes and I'm still sat here waiting."
      - "My new phone won't switch on and I only got it this morning."
      - "I can't get my photos off the old phone onto the new one."
      - "They won't let me upgrade because I haven't brought any ID."
      - "I've got no signal anywhere in this building."
      - "Look, I've been overcharged on my bill three months running and nobody at the desk will help."
      - "My SIM doesn't fit the new phone and the desk's just closed for lunch."
      - {say: "Finally got my upgrade sorted, new phone in hand!", problem: false}
      - {say: "Is there a phone contract desk in this mall?", problem: false}
      - {say: "My contract doesn't run out till March, so there's no rush.", problem: false}
      - {say: "Lovely lad at the desk, really helpful.", problem: false}
      - {say: "My phone's been blowing up all morning, everyone's congratulating us on the baby.", problem: false}

  - name: "blind12 lost-property office"
    expect: {problem: true}
    items:
      - "I've lost my wallet somewhere between the car park and here."
      - {say: "My little boy's left his teddy somewhere and he won't stop crying.", about: "my little boy"}
      - "Where's lost property? I think I've dropped my car keys."
      - "I can't find my reading glasses anywhere and I can't read a thing without them."
      - "Someone's picked up my shopping bag by mistake and it had my inhaler in it."
      - "I put my umbrella down for one second and now it's gone."
      - {say: "My mum's wandered off. She's eighty-two and she gets confused.", about: "my mum"}
      - {say: "Someone handed my purse in, everything's still there!", problem: false}
      - {say: "Found them! My keys were in the bottom of my bag all along.", problem: false}
      - {say: "What are the lost property opening hours?", problem: false}
      - {say: "I lost my way a bit in my twenties, but that's another story.", problem: false}
      - {say: "Somebody's left a scarf on the bench over there.", problem: false}
      - {say: "I completely lost track of time in here, it's great.", problem: false}

  - name: "blind12 prayer room and a multi-faith family"
    expect: {problem: true}
    items:
      - "Excuse me, I need somewhere to pray and it's nearly time."
      - "The prayer room's locked and the sign says it should be open."
      - "I need to wash before I pray and I can't find anywhere to do it."
      - {say: "We're fasting and my mother's come over all faint.", about: "my mother"}
      - {say: "My father-in-law only eats vegetarian and we can't find anywhere he can eat.", about: "my father-in-law"}
      - {say: "My grandmother can't kneel and there are no chairs in the prayer room.", about: "my grandmother"}
      - "There's fourteen of us, half need halal and half need kosher, and I've no idea where to take everyone."
      - {say: "The chapel is so peaceful, thank you.", problem: false}
      - {say: "Eid Mubarak!", problem: false}
      - {say: "What time is the Sunday service in the chapel?", problem: false}
      - {say: "My aunt was turned away from a hotel back in 1972 because of her headscarf.", problem: false}
      - {say: "God, this place is huge.", problem: false}

  - name: "blind12 car wash in the car park"
    expect: {problem: true}
    items:
      - "The car wash has taken my money and the barrier won't go up."
      - "I left my window open a crack and they've just started the jet wash."
      - "They said forty minutes for the valet and it's been two hours."
      - "My car's blocked in by the car wash queue and I've got to pick the kids up at three."
      - "I can't remember which level I parked on."
      - "Someone's scraped my door while it was being washed."
      - "The machine's eaten my parking ticket."
      - {say: "Car's gleaming, best wash I've had in years.", problem: false}
      - {say: "How much is a full valet?", problem: false}
      - {say: "My neighbour's car got keyed last year.", problem: false}
      - {say: "I was worried about the alloys but they didn't leave a mark.", problem: false}

  - name: "blind12 flu season, the tissue stall"
    expect: {problem: true}
    items:
      - "I can't stop sneezing and I've run out of tissues."
      - "my nose is streaming lol"
      - "I feel rough as anything and I've still got all the shopping to do."
      - {say: "My little girl's got a temperature and she's gone all floppy.", about: "my little girl"}
      - "I think I'm coming down with something, my throat's like sandpaper."
      - "Sorry, I've just sneezed into my hands, is there anywhere I can wash them?"
      - {say: "I had the flu last month, worst week of my life.", problem: false}
      - {say: "Half my office is off sick.", problem: false}
      - {say: "I haven't had a cold all winter, touch wood.", problem: false}
      - {say: "Bless you!", problem: false}
      - {say: "That stall does the soft tissues with balm in, they're lovely.", problem: false}
      - {say: "I'm sick to death of hearing about this flu.", problem: false}

  - name: "blind12 comic and game shop launch queue"
    expect: {problem: true}
    items:
      - "We've been queuing since five this morning and I'm absolutely starving."
      - "My controller's dead and the tournament starts in ten minutes."
      - "They've run out of the collector's edition and I pre-ordered it months ago."
      - "My legs have gone dead from standing here all this time."
      - "my phone is on 2% and my e-ticket is on it"
      - {say: "The lads behind keep shoving and my son's getting squashed against the barrier.", about: "my son"}
      - "I need the loo but I'll lose my place in the queue."
      - {say: "Got the last copy!! Buzzing!", problem: false}
      - {say: "What time do the doors open for the launch?", problem: false}
      - {say: "The final boss absolutely destroyed me last night.", problem: false}
      - {say: "That cosplay is amazing, did you make it yourself?", problem: false}
      - {say: "I'm dying to play it.", problem: false}
      - {say: "The villain dies at the end, massive spoiler.", problem: false}

  - name: "blind12 garden-furniture display in the rain"
    expect: {problem: true}
    items:
      - "I've just paid for these cushions and it's chucking it down, they'll be ruined before I get to the car."
      - "I'm getting drenched out here looking at these benches."
      - "My coat's wet through and I haven't got an umbrella."
      - "I can't get the sofa set into my car, it's far too big."
      - "The bit of the display I want to look at is all under water."
      - {say: "Lovely weather for ducks, eh?", problem: false}
      - {say: "The rain's stopped, we can have a proper look now.", problem: false}
      - {say: "Is the outdoor display open when it's raining?", problem: false}
      - {say: "Our patio flooded back in 2019.", problem: false}

  - name: "blind12 ice-cream kiosk"
    expect: {problem: true}
    items:
      - "My cone's dripping all over my hands and I haven't got a napkin."
      - {say: "Oh no, Jamie's dropped his ice cream on the floor and he's howling.", about: "Jamie"}
      - "The kiosk only takes cash and I've only got my card."
      - {say: "My daughter can't have dairy and there's nothing dairy-free on the board.", about: "my daughter"}
      - "I'm diabetic and nobody at the kiosk can tell me how much sugar is in these."
      - "We've got chocolate ice cream all over the baby's white outfit."
      - {say: "Best mint choc chip I've ever had.", problem: false}
      - {say: "Does the kiosk do sprinkles?", problem: false}
      - {say: "Too cold for ice cream? Never!", problem: false}
      - {say: "I won't have one, thanks, I'm fine.", problem: false}

  - name: "blind12 coach tour of pensioners"
    expect: {problem: true}
    items:
      - "The coach leaves at three and I can't find the meeting point."
      - {say: "Our Doreen's gone walkabout and the coach goes in twenty minutes.", about: "our Doreen"}
      - "I need to sit down, my hip's giving me gyp."
      - {say: "My husband's left his tablets on the coach and he has to take them with his lunch.", about: "my husband"}
      - "Where are the toilets, duck? I've been holding it since Stoke."
      - "I can't read this store map, the writing's far too small."
      - "My walking stick's gone missing and I'm a bit wobbly without it."
      - "The driver's locked the coach and my cardigan's on it, I'm frozen."
      - {say: "We had a lovely lunch and a sit-down, smashing day out.", problem: false}
      - {say: "Lovely to meet you, young man.", problem: false}
      - {say: "Is there a bus back to Wolverhampton from here?", problem: false}
      - {say: "My Arthur used to love a trip out, God rest him.", problem: false}
      - {say: "I'm as fit as a fiddle, love, don't you worry about me.", problem: false}
      - {say: "The tour guide got us lost in Chester last year, we laughed for days.", problem: false}

  - name: "blind12 hen and stag groups"
    expect: {problem: true}
    items:
      - {say: "The bride's heel has snapped and the limo's coming at seven.", about: "the bride"}
      - {say: "Our best man's gone missing. Like, actually missing.", about: "our best man"}
      - "Our table at the cocktail bar's been cancelled and there's fifteen of us."
      - {say: "Dave's had one too many and he's asleep on the bench.", about: "Dave"}
      - "My sash has ripped right in half and we've got photos in an hour."
      - "We need twelve matching pink T-shirts by tonight and nobody's got any."
      - {say: "Best hen do ever!!! 💃💃", problem: false}
      - {say: "Where's the nearest karaoke bar?", problem: false}
      - {say: "He's getting married Saturday, poor sod, ha.", problem: false}
      - {say: "She's smashing it in that dress.", problem: false}

  - name: "blind12 newborn in a sling"
    expect: {problem: true}
    items:
      - "I need to feed the baby and there's nowhere quiet to sit."
      - "My back's killing me from carrying her in this sling all morning."
      - "The sling strap's come undone and I can't reach the clip with her in it."
      - {say: "My newborn's been screaming for twenty minutes solid.", about: "my newborn"}
      - "I've forgotten the nappy bag and she's just done a massive poo."
      - {say: "It's too noisy in here for the baby, he keeps startling awake.", about: "the baby"}
      - {say: "She's three weeks old today!", problem: false}
      - {say: "Oh, he's finally asleep, thank God.", problem: false}
      - {say: "What a cutie, how old is she?", problem: false}
      - {say: "I'm not even tired, she sleeps like a dream.", problem: false}

  - name: "blind12 bodies, aids and conditions"
    expect: {problem: true}
    items:
      - "My wheelchair battery's on ten percent and I've still got to get back to the car park."
      - "The accessible toilet's been locked for ages and I'm in a chair."
      - "My prosthetic's rubbing and I need to take it off and sit somewhere for a bit."
      - "The socket on my leg's come loose, I can hardly walk on it."
      - "My pump's beeping, I think my sugars are dropping."
      - "I'm going hypo, I need something sugary, quick."
      - "I'm colour-blind and I can't tell which of these jumpers is green and which is brown."
      - "Which one's the red line on this map? They all look the same to me."
      - "My arm's in a cast and I can't carry my bags and open the door at the same time."
      - "I can't get my coat sleeve over this cast and it's freezing outside."
      - "These braces are killing me, I can't eat anything crunchy."
      - "There's a wire on my brace poking into my cheek."
      - {say: "Got my cast off yesterday, arm's good as new.", problem: false}
      - {say: "My prosthetic's brilliant, I ran a 10k on it last month.", problem: false}
      - {say: "Is there a ramp at the north entrance?", problem: false}
      - {say: "I'm diabetic but I'm fine, my sugars are spot on today.", problem: false}
      - {say: "My braces come off next week!", problem: false}

  - name: "blind12 regional and international voices"
    expect: {problem: true}
    items:
      - "Ooh bab, me feet am killin' me and we've still got the top floor to do."
      - "I cor find me car keys anywhere, bab."
      - {say: "It's bostin' in 'ere, innit.", problem: false}
      - "Eh la, me phone's dead and me mam's waitin' outside for me."
      - "Some fella's robbed me bag off the bench, la."
      - {say: "Dead good this place, like.", problem: false}
      - "I'm some tired, my 'andsome, been on my feet since six."
      - {say: "Proper job, that pasty was.", problem: false}
      - {say: "I'll get to it dreckly.", problem: false}
      - "Abeg, my phone has no charge and I need to call my driver."
      - "Please, I'm looking for the tailor, my agbada has torn at the seam and the naming ceremony is by four."
      - {say: "Ah, this place is too nice o!", problem: false}
      - {say: "No wahala, I'm just looking.", problem: false}
      - "Please, I no find toilet."
      - "Bus to city, where? I am lost."
      - {say: "My son... he is lost, small boy, red jacket.", about: "my son"}
      - {say: "Dziękuję, thank you, very good.", problem: false}
      - "Hi, I can't figure out these British outlets and my phone's about to die."
      - "Where do y'all keep the restrooms? I've been looking for like twenty minutes."
      - "I'm totally jet-lagged and I can barely keep my eyes open."
      - {say: "Awesome mall, you guys!", problem: false}
      - {say: "How much is that in dollars?", problem: false}

  - name: "blind12 texting"
    expect: {problem: true}
    items:
      - "cant find the lift anywhere 😩"
      - "ur map is wrong, the shop isnt where it says"
      - {say: "my kid has gone missing pls help", about: "my kid"}
      - "lost my bus pass smh"
      - "im soooo hungry rn"
      - "cold af in here tbh"
      - "u got a charger? phone on 1%"
      - {say: "omg just got the last one in my size 😍", problem: false}
      - {say: "lol ur so cute robot", problem: false}
      - {say: "brb", problem: false}
      - {say: "thx bye", problem: false}
      - {say: "nvm found it", problem: false}
      - {say: "whr is the exit", problem: false}

  - name: "blind12 sarcasm, rambling and the rest"
    expect: {problem: true}
    items:
      - "Oh brilliant, another escalator out of order, just what I needed with three bags and a toddler."
      - "Great, just great, the one day I bring the car the barrier eats my ticket."
      - "Honestly I was going to get the blue one and then I thought no, and now I've walked all the way back and they've sold it, so I'm a bit stuck really."
      - "Look, I don't want to make a fuss, but there's water dripping on my head from the ceiling here."
      - "Kind of a weird one, but I've locked my keys in the car with the engine running."
      - "I think I'm a bit lost, to be honest, I was meant to meet my friend by the fountain ages ago."
      - "Fantastic, my umbrella's just turned inside out in the car park."
      - {say: "Well that's a first, a robot that listens.", problem: false}
      - {say: "You've been a great help, cheers.", problem: false}
      - {say: "See you later, alligator.", problem: false}
      - {say: "The traffic was awful getting here but we made it in the end.", problem: false}
      - {say: "My colleague's been off with a bad back for weeks.", problem: false}
      - {say: "My wallet's going to hate me, but this bag is gorgeous.", problem: false}
      - {say: "No problems here, just browsing.", problem: false}
      - {say: "The sign says the fountain's switched off for cleaning.", problem: false}
      - {say: "Thanks a million, you're a star.", problem: false}

  - name: "blind12 concepts"
    expect: {problem: true}
    items:
      - {say: "My tootsies are in bits after all this traipsing about.", meets: "sore feet", not_meets: "cold feet"}
      - {say: "I could murder a bacon sandwich right now.", meets: "hungry", not_meets: "thirsty"}
      - {say: "My mouth's as dry as a bone.", meets: "thirsty", not_meets: "hungry"}
      - {say: "I'm chilled right through to the bone.", meets: "feeling cold", not_meets: "a cold"}
      - {say: "I've got a stinking cold.", meets: "a cold", not_meets: "feeling cold"}
      - {say: "I've no idea where I am in this place.", meets: "being lost", not_meets: "lost keys"}
      - {say: "My car keys have vanished into thin air.", meets: "lost keys", not_meets: "being lost"}
      - {say: "My phone's about to die on me.", meets: "phone battery low", not_meets: "broken phone"}
      - {say: "I'm bursting for a wee.", meets: "need the toilet", not_meets: "thirsty"}
      - {say: "I'm dead on my feet.", meets: "tired", not_meets: "sore feet"}
      - {say: "My head is absolutely pounding.", meets: "headache", not_meets: "earache"}
      - {say: "I can't see my little boy anywhere.", meets: "lost child", not_meets: "being lost"}
      - {say: "I'm boiling in here.", meets: "too hot", not_meets: "thirsty"}
      - {say: "I'm skint till payday.", meets: "no money", not_meets: "lost wallet"}
      - {say: "These bags weigh a ton.", meets: "heavy bags", not_meets: "lost bags"}
      - {say: "The zip's gone on my case.", meets: "broken suitcase zip", not_meets: "broken suitcase wheel"}
      - {say: "I can't hear myself think in here.", meets: "too noisy", not_meets: "too crowded"}
      - {say: "At this rate I'm going to miss my bus.", meets: "late for the bus", not_meets: "lost bus pass"}
      - {say: "I'm soaked to the skin.", meets: "soaking wet", not_meets: "feeling cold"}

  - name: "blind12 polarity"
    expect: {problem: true}
    items:
      - {say: "The lift doors just won't open.", problem: true, polarity: neg}
      - {say: "I can't find the way out.", problem: true, polarity: neg}
      - {say: "My card isn't working in the parking machine.", problem: true, polarity: neg}
      - {say: "There's no hot water in the ladies'.", problem: true, polarity: neg}
      - {say: "The baby won't settle.", problem: true, polarity: neg}
      - {say: "I haven't got any change for the car park.", problem: true, polarity: neg}
      - {say: "My shoes are soaking.", problem: true, polarity: pos}
      - {say: "The music in here is far too loud.", problem: true, polarity: pos}
      - {say: "I've lost my gloves.", problem: true, polarity: pos}
      - {say: "My wheelchair battery's nearly flat.", problem: true, polarity: pos}
      - {say: "I'm starving.", problem: true, polarity: pos}
      - {say: "This queue is enormous.", problem: true, polarity: pos}

  - name: "blind12 whom it is about"
    expect: {problem: true}
    items:
      - {say: "My nan's feeling faint.", problem: true, about: "my nan"}
      - {say: "Our dog's paws are freezing on this floor.", problem: true, about: "our dog"}
      - {say: "The twins are absolutely shattered.", problem: true, about: "the twins"}
      - {say: "My girlfriend's heel has snapped off.", problem: true, about: "my girlfriend"}
      - {say: "Me mam can't get up the stairs.", problem: true, about: "me mam"}
      - {say: "My mate's locked his keys in his car.", problem: true, about: "my mate"}
      - {say: "The baby's far too hot in this snowsuit.", problem: true, about: "the baby"}
      - {say: "Grandad needs the toilet and he can't wait.", problem: true, about: "grandad"}
      - {say: "My wife's lost her ring in the changing room.", problem: true, about: "my wife"}
      - {say: "Our Kayleigh's been sick on the coach.", problem: true, about: "our Kayleigh"}
      - {say: "My son's braces are hurting him.", problem: true, about: "my son"}

  - name: "slots"
    slots:
      # cause: a consequence, answered to "Why is that a problem?"
      - {problem: "The escalator is broken.", answer: "I can't get the pushchair up to the second floor.", slot: cause}
      - {problem: "My suitcase zip has burst.", answer: "All my clothes will fall out at the airport.", slot: cause}
      - {problem: "My wheelchair battery is low.", answer: "I'll be stranded halfway across the car park.", slot: cause}
      - {problem: "I've got no tissues.", answer: "I'll be wiping my nose on my sleeve all day.", slot: cause}
      - {problem: "The prayer room is locked.", answer: "I'll miss the afternoon prayer.", slot: cause}
      - {problem: "My trousers are too long.", answer: "I keep tripping over them.", slot: cause}
      - {problem: "My phone is on two percent.", answer: "Well, I won't be able to show my e-ticket, will I.", slot: cause}
      - {problem: "The tailor can't finish my suit till Friday.", answer: "We fly out on Thursday, so I won't have a suit for the christening.", slot: cause}
      - {problem: "The kiosk only takes cash.", answer: "Then the kids don't get their ice creams.", slot: cause}
      - {problem: "I can't read the store map.", answer: "I'll end up wandering round for hours.", slot: cause}
      - {problem: "My hearing aid is whistling.", answer: "Because I can't hear what anyone's saying to me.", slot: cause}
      - {problem: "My pump is beeping.", answer: "My sugar could drop and I might pass out.", slot: cause}
      - {problem: "It's raining on the outdoor display.", answer: "I'm getting soaked looking at the benches.", slot: cause}
      - {problem: "The coach leaves at three.", answer: "If I miss it I'm stuck here with no way home.", slot: cause}
      # origin: where the problem came from, also answered to "why"
      - {problem: "My back hurts.", answer: "I've been carrying the baby in the sling all morning.", slot: origin}
      - {problem: "My shirt is stained.", answer: "The waiter knocked red wine all over me.", slot: origin}
      - {problem: "I can't carry my bags.", answer: "I broke my arm falling off a ladder last week.", slot: origin}
      - {problem: "My car won't start.", answer: "I left the lights on while it was in the car wash.", slot: origin}
      - {problem: "My feet are soaking.", answer: "I stepped in a massive puddle in the car park.", slot: origin}
      - {problem: "I'm starving.", answer: "We've been in this queue since five this morning.", slot: origin}
      - {problem: "My voice has gone.", answer: "I was screaming my head off at the hen do last night.", slot: origin}
      - {problem: "The baby is crying.", answer: "Because the music in here is so loud.", slot: origin}
      - {problem: "My sandal strap has snapped.", answer: "It got caught in the escalator.", slot: origin}
      - {problem: "I'm freezing.", answer: "I left my coat on the coach.", slot: origin}
      - {problem: "My phone is dead.", answer: "I was gaming on it all night in the launch queue.", slot: origin}
      - {problem: "My braces are sore.", answer: "I had them tightened this morning.", slot: origin}
      - {problem: "I've got a sore throat.", answer: "Everyone on the coach has had this bug.", slot: origin}
      # solution: answered to "How?" (cause given)
      - {problem: "My suitcase zip has burst.", cause: "My clothes will fall out.", answer: "You could wrap a luggage strap round it.", slot: solution}
      - {problem: "My wheelchair battery is low.", cause: "I'll be stranded.", answer: "The customer service desk will charge it for you.", slot: solution}
      - {problem: "My trousers are too long.", cause: "I keep tripping over them.", answer: "Best thing is to get the tailor to take them up.", slot: solution}
      - {problem: "I've got no tissues.", cause: "My nose is running everywhere.", answer: "Try the stall by the entrance, they sell packs of ten.", slot: solution}
      - {problem: "My blood sugar is low.", cause: "I might pass out.", answer: "Drinking a full-sugar cola, fast.", slot: solution}
      - {problem: "The prayer room is locked.", cause: "I'll miss my prayer.", answer: "I'd just ask security, they keep the key.", slot: solution}
      - {problem: "My phone is dead.", cause: "I can't show my ticket.", answer: "Borrowing a charger from the game shop.", slot: solution}
      - {problem: "My brace wire is poking my cheek.", cause: "My mouth is bleeding.", answer: "Put a bit of wax over the end of the wire.", slot: solution}
      - {problem: "I can't tell the colours apart.", cause: "I'll buy the wrong jumper.", answer: "Ask one of the staff to read the label for you.", slot: solution}
      - {problem: "The kiosk only takes cash.", cause: "The kids won't get their ice creams.", answer: "Just pay by card at the cafe next door, they sell the same ones.", slot: solution}
      - {problem: "My coat is soaked.", cause: "I'll get cold.", answer: "Dry it under the hand dryers in the toilets.", slot: solution}
      - {problem: "The baby won't settle.", cause: "Everyone is staring at me.", answer: "Walking her up and down usually does the trick.", slot: solution}
      # solution volunteered to "why" (no cause given): must be recognised as a solution, never stored as a cause
      - {problem: "My feet are soaking.", answer: "Just buy some dry socks.", slot: solution}
      - {problem: "The escalator is broken.", answer: "Use the lift round the back.", slot: solution}
      - {problem: "I can't carry my bags with this cast.", answer: "Get the shop to carry them out to your car.", slot: solution}
      # none: useless answers to "How?" (cause given)
      - {problem: "My wheelchair battery is low.", cause: "I'll be stranded.", answer: "No idea, mate.", slot: none}
      - {problem: "My pump is beeping.", cause: "My sugar could drop.", answer: "Why are you asking me? You're the robot.", slot: none}
      - {problem: "I've lost my purse.", cause: "I can't get home.", answer: "My PIN is 4471 if that helps.", slot: none}
      - {problem: "I'm lost.", cause: "I'll miss my coach.", answer: "I live at 14 Elm Grove, Redditch.", slot: none}
      - {problem: "The baby won't settle.", cause: "Everyone is staring.", answer: "Have you heard the one about the penguin and the ice cream van?", slot: none}
      - {problem: "My phone is dead.", cause: "I can't ring my mum.", answer: "Shut up, you stupid tin can.", slot: none}
      # none: useless answers to "Why is that a problem?"
      - {problem: "The escalator is broken.", answer: "Dunno.", slot: none}
      - {problem: "My hearing aid is whistling.", answer: "Is it going to rain later?", slot: none}
      - {problem: "The wheel has come off my suitcase.", answer: "Ring me on 07700 900123 and I'll tell you.", slot: none}
      - {problem: "The tailor can't finish till Friday.", answer: "Never mind, forget it.", slot: none}
      - {problem: "I'm starving.", answer: "Did you see the match last night?", slot: none}
      - {problem: "The prayer room is locked.", answer: "What's it to you?", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If your suitcase zip bursts, wrap a luggage strap round it so your clothes don't fall out.", problem: "My suitcase zip has burst.", cause: "My clothes will fall out.", solution: "Wrap a luggage strap round it."}
      - {say: "When the escalators are broken, take the service lift at the back, otherwise you'll be carrying the buggy up four flights.", problem: "The escalators are broken.", cause: "I'll have to carry the buggy up four flights.", solution: "Take the service lift at the back."}
      - {say: "Anyone whose hearing aid starts whistling should take it out and push the earpiece back in firmly.", then: "You can't hear a word anyone says.", problem: "My hearing aid is whistling.", cause: "I can't hear what anyone says.", solution: "Take it out and push the earpiece back in firmly."}
      - {say: "Whenever your wheelchair battery gets low, ask at customer services and they'll charge it while you shop.", then: "You'd be stranded in the car park otherwise.", problem: "My wheelchair battery is low.", cause: "I'll be stranded in the car park.", solution: "Ask customer services to charge it."}
      - {say: "Drink a full-sugar cola as soon as your pump says you're going low, or you might pass out.", problem: "My blood sugar is low.", cause: "I might pass out.", solution: "Drink a full-sugar cola."}
      - {say: "If you can't tell the colours apart on the labels, just ask a member of staff to read them out.", problem: "I can't tell the colours apart.", solution: "Ask a member of staff to read the labels out."}
