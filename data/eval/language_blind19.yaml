# Language evaluation set "blind19".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and /work/main/docs/dialogue-suite-format.md; no code,
# data, lexicons, tests or other evaluation sets of the project were read, and the system was not run. Every utterance was written
# as people talk, not from any word list.
#
# Settings (all new to this set): climbing wall, soft play for toddlers, bookshop reading corner,
# hairdresser's wash basin, jewellery repair counter, alterations kiosk, vintage clothes market,
# piercing studio, ice-cream parlour, bridal shop fitting room, electronics demo wall,
# baby-changing room, kitchenware demo, art exhibition in the atrium, taxi rank outside the mall,
# mall security office, wool and knitting shop, musical instrument shop, gaming shop tournament.
#
# Speakers: elderly people, children, teenagers texting (no apostrophes, "u", "rn", "ngl", "fr"),
# parents with babies and toddlers, a wheelchair user, a deaf person typing, someone with a guide
# dog, someone with anxiety, learners of English (Polish, Portuguese, Turkish, Vietnamese, Urdu,
# French speakers), regional British (Welsh valleys, Black Country, Bristol, Norfolk, Newcastle,
# Glasgow, Belfast), New Zealand, Jamaican, Ghanaian, Singaporean and Irish English; with typos,
# hedges, rambling, politeness, sarcasm, companions' troubles and two troubles in one sentence.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with
#                    them, here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words, negated trouble ("nothing wrong"), facts nobody is troubled by,
#                    thanks and goodbyes.
#   about:     whose problem it is, as said (only when it is not the speaker's).
#   polarity:  neg = the trouble is a negated or failed state (won't, can't, isn't working),
#              pos otherwise; only where clear.
#   concepts:  meets = a concept the utterance's problem is an instance of;
#              not_meets = a near miss it must not be taken for.
#   slots:     answer to "Why is that a problem?" (no cause given): cause = consequence,
#              origin = where it came from, none = refusal/joke/insult/private info/unrelated/
#              dunno/question. With a cause given, the answer to "How can it be solved?":
#              solution = a fix, none = as above (and harmful "fixes").
#   lessons:   one sentence (or two turns with `then`) teaching a whole problem/cause/solution.

sections:
  - name: "blind19 climbing wall"
    expect: {problem: true}
    items:
      - {say: "My hands are so sweaty I keep slipping off the holds.", polarity: pos}
      - {say: "These hire shoes are pinching my toes something awful.", polarity: pos}
      - {say: "Duw, my arms are gone, I can't hold on no more, mun."}
      - {say: "My daughter's stuck halfway up and she's too scared to come down.", about: "my daughter"}
      - {say: "sorry to bother you but the harness wont tighten properly", polarity: neg}
      - {say: "I can't reach the next hold, I'm too short for this route.", polarity: neg}
      - {say: "The auto belay on the end wall isn't working.", polarity: neg}
      - {say: "I absolutely smashed that route, I'm buzzing!", problem: false}
      - {say: "I fell off the wall last summer and hurt my wrist, but it healed fine.", problem: false}
      - {say: "My brother in Canada broke his ankle bouldering.", problem: false}
      - {say: "What time does the climbing wall close tonight?", problem: false}
      - {say: "Nothing wrong with the ropes, the instructor checked them twice.", problem: false}

  - name: "blind19 soft play for toddlers"
    expect: {problem: true}
    items:
      - {say: "I've left the nappy bag in the car and she needs changing now.", polarity: pos}
      - {say: "My little one keeps getting knocked over by the bigger kids.", about: "my little one", polarity: pos}
      - {say: "It's so loud in here my head is pounding.", polarity: pos}
      - {say: "My son has lost his shoe in the ball pit.", about: "my son", polarity: pos}
      - {say: "The baby won't settle, there's no quiet spot anywhere.", about: "the baby", polarity: neg}
      - {say: "Please, I cannot find a highchair and my arms are so tired from holding him."}
      - {say: "Sorry, sorry, my boy's bumped his head on the slide, is there an ice pack anywhere?", about: "my boy", polarity: pos}
      - {say: "Ella loves the slide, she's been down it twenty times!", problem: false}
      - {say: "He had a meltdown earlier but he's happy as Larry now.", problem: false}
      - {say: "My sister's kids are a nightmare, thank God they're at home with her.", problem: false}
      - {say: "How old do they have to be for the big frame?", problem: false}
      - {say: "No bumps, no tears, honestly a miracle.", problem: false}

  - name: "blind19 bookshop reading corner"
    expect: {problem: true}
    items:
      - {say: "Oh dear, the print in this one is far too small for my old eyes.", polarity: pos}
      - {say: "I can't find the second book in the series anywhere.", polarity: neg}
      - {say: "The armchair in the reading corner is wobbly and I nearly went over.", polarity: pos}
      - {say: "There's a horrible draught from that door, I'm frozen sat here.", polarity: pos}
      - {say: "my grandad cant hear me reading to him over the music", about: "my grandad", polarity: neg}
      - {say: "I've spilt my coffee all over a book I haven't paid for yet.", polarity: pos}
      - {say: "Excuse me, the reading lamp isn't working.", polarity: neg}
      - {say: "This thriller is killing me, I can't put it down!", problem: false}
      - {say: "Have you got anything by Zadie Smith?", problem: false}
      - {say: "The main character has a terrible problem with his landlord.", problem: false}
      - {say: "I lost my library card ages ago but got a new one.", problem: false}
      - {say: "Lovely quiet spot, this. Not a thing to complain about.", problem: false}

  - name: "blind19 hairdresser's wash basin"
    expect: {problem: true}
    items:
      - {say: "Ow, this water is scalding my scalp.", polarity: pos}
      - {say: "my neck is killing me on this sink", polarity: pos}
      - {say: "The shampoo's gone in my eyes and they're stinging like mad.", polarity: pos}
      - {say: "The basin is too high, I can't lean back in my wheelchair."}
      - {say: "There's water dripping all down the back of my top.", polarity: pos}
      - {say: "My mum can't tip her head back that far, she's had an operation on her neck.", about: "my mum", polarity: neg}
      - {say: "Ooh bab, this chair don't go down far enough, me back's in agony."}
      - {say: "The water's lovely and warm, perfect.", problem: false}
      - {say: "My hair was a disaster last time but Jade sorted it out.", problem: false}
      - {say: "Can I book in for a trim next Friday?", problem: false}
      - {say: "Oh, this head massage is torture, don't you dare stop!", problem: false}
      - {say: "Not a single tangle, it's a miracle.", problem: false}

  - name: "blind19 jewellery repair"
    expect: {problem: true}
    items:
      - {say: "The clasp on my bracelet won't close.", polarity: neg}
      - {say: "I've lost a stone out of my engagement ring, I'm devastated.", polarity: pos}
      - {say: "My watch strap has split and I'm scared the watch will fall off.", polarity: pos}
      - {say: "Is very tight, this ring, I cannot take it off my finger.", polarity: neg}
      - {say: "My wife's just dropped her earring back down the gap by the counter.", about: "my wife", polarity: pos}
      - {say: "Ma chain's aw tangled in a knot an' ah cannae get it oot.", polarity: neg}
      - {say: "This cheap ring is turning my finger green.", polarity: pos}
      - {say: "My nan's ring got fixed here years ago, good as new.", problem: false}
      - {say: "How much is it to engrave a locket?", problem: false}
      - {say: "This necklace is to die for!", problem: false}
      - {say: "Thankfully nothing's broken, I just want it cleaned.", problem: false}
      - {say: "My cousin in Lagos lost his wedding ring swimming.", problem: false}

  - name: "blind19 alterations kiosk"
    expect: {problem: true}
    items:
      - {say: "These trousers are way too long, I keep standing on the hems.", polarity: pos}
      - {say: "The zip on my coat is stuck and I can't get it off."}
      - {say: "Button is come off my shirt and I have job interview at two o'clock.", polarity: pos}
      - {say: "My jacket sleeves are too short, my wrists are poking out.", polarity: pos}
      - {say: "I've split my trousers right up the back seam, I'm mortified.", polarity: pos}
      - {say: "my school skirt doesnt fit anymore and my mum is gonna kill me", polarity: neg}
      - {say: "My husband's in the changing room and his suit won't button up.", about: "my husband", polarity: neg}
      - {say: "The dress fits like a glove now, thank you so much.", problem: false}
      - {say: "I tore my jeans last week but the lady here sorted them.", problem: false}
      - {say: "Do you do curtains as well?", problem: false}
      - {say: "These flares are criminal, I love them.", problem: false}
      - {say: "There's nothing wrong with it, I just fancy different buttons.", problem: false}

  - name: "blind19 vintage clothes market"
    expect: {problem: true}
    items:
      - {say: "This jacket stinks of mothballs, I can't wear it like this."}
      - {say: "There's no mirror anywhere to try this on.", polarity: neg}
      - {say: "The stall only takes cash and I haven't got any on me.", polarity: neg}
      - {say: "I've found the perfect coat but it's a size too small.", polarity: pos}
      - {say: "Me feet are killing me, I've been round every stall twice.", polarity: pos}
      - {say: "Thass a rum ol' job, the lining of this jacket's all torn.", polarity: pos}
      - {say: "Excuse, where I can change? My girlfriend want to try this dress and there is no curtain.", polarity: neg}
      - {say: "everything here is sick fr, best market ever", problem: false}
      - {say: "My grandma used to have a coat just like this one.", problem: false}
      - {say: "Is this stall here every Saturday?", problem: false}
      - {say: "The moth holes were bad but the seller patched them up before I bought it.", problem: false}
      - {say: "Back in the seventies you couldn't get clothes like these for love nor money.", problem: false}

  - name: "blind19 piercing studio"
    expect: {problem: true}
    items:
      - {say: "My new ear piercing is throbbing.", polarity: pos}
      - {say: "i think my nose stud is infected its all red and hot", polarity: pos}
      - {say: "The earring back won't go on, it's too fiddly.", polarity: neg}
      - {say: "My daughter's ear is bleeding a bit after the piercing.", about: "my daughter", polarity: pos}
      - {say: "I'm feeling a bit faint, can I sit down somewhere?", polarity: pos}
      - {say: "im deaf so i cant hear when they call my name from the desk", polarity: neg}
      - {say: "The wait is an hour long and my bus goes at half past.", polarity: pos}
      - {say: "Didn't hurt one bit, I don't know what I was worried about.", problem: false}
      - {say: "My ears got infected when I was a teenager.", problem: false}
      - {say: "Do you do helix piercings?", problem: false}
      - {say: "My tongue piercing healed perfectly.", problem: false}
      - {say: "My mate's eyebrow ring got caught on his jumper yesterday, he's at home now.", problem: false}

  - name: "blind19 ice-cream parlour"
    expect: {problem: true}
    items:
      - {say: "My ice cream is melting all down my hand.", polarity: pos}
      - {say: "My lad's dropped his cone on the floor and he's in bits.", about: "my lad", polarity: pos}
      - {say: "I'm lactose intolerant and there's nothing here I can eat.", polarity: neg}
      - {say: "Aiyo, so cold until my teeth pain already.", polarity: pos}
      - {say: "There's no spoons left at the counter.", polarity: neg}
      - {say: "A wasp keeps going for my sundae, in December of all things.", polarity: pos}
      - {say: "The card machine isn't taking my card.", polarity: neg}
      - {say: "This pistachio is wicked, no joke.", problem: false}
      - {say: "Sorry, I was freezing earlier but I've warmed up now.", problem: false}
      - {say: "What's the flavour of the week?", problem: false}
      - {say: "Ice cream in December, I must be mad!", problem: false}
      - {say: "No nuts in this one? You sure? Great, thanks.", problem: false}

  - name: "blind19 bridal shop fitting room"
    expect: {problem: true}
    items:
      - {say: "The dress is too tight across the back and I can hardly breathe.", polarity: pos}
      - {say: "I can't reach the zip at the back.", polarity: neg}
      - {say: "My sister's veil is caught on the hook and it's starting to rip!", about: "my sister", polarity: pos}
      - {say: "The fitting room is too small to get the skirt in.", polarity: pos}
      - {say: "ngl these heels are destroying my feet rn", polarity: pos}
      - {say: "I've got a big make-up mark on the white lace.", polarity: pos}
      - {say: "Sorry to be a pain, but the light in here is so dim I can't see the colour properly."}
      - {say: "You look stunning, you'll knock him dead.", problem: false}
      - {say: "I was a nervous wreck at my first wedding, forty years ago.", problem: false}
      - {say: "Is it bad luck if the groom sees the dress?", problem: false}
      - {say: "My friend's wedding got called off, poor thing, but that was back in June.", problem: false}
      - {say: "It fits! After all that worrying, it actually fits.", problem: false}

  - name: "blind19 electronics demo wall"
    expect: {problem: true}
    items:
      - {say: "The demo tablet has frozen and won't do anything.", polarity: neg}
      - {say: "My phone's on one percent and I need it for my boarding pass.", polarity: pos}
      - {say: "The headphones on the display don't work.", polarity: neg}
      - {say: "I can't hear these speakers properly, it's too noisy here.", polarity: neg}
      - {say: "Oops, my son's pressed something and now the screen is all in Chinese.", polarity: pos}
      - {say: "That big TV is so bright it's giving me a headache.", polarity: pos}
      - {say: "Please, my phone has gone off and it won't come back on.", polarity: neg}
      - {say: "That new camera is wicked, the zoom is mental.", problem: false}
      - {say: "My old laptop used to crash every day, glad I got rid of it.", problem: false}
      - {say: "Does this one come in silver?", problem: false}
      - {say: "Your screen isn't broken, it's just in demo mode.", problem: false}
      - {say: "My dad's printer back in Swansea is always jamming.", problem: false}

  - name: "blind19 baby-changing room"
    expect: {problem: true}
    items:
      - {say: "There's no changing mat in here.", polarity: neg}
      - {say: "The nappy bin is overflowing.", polarity: pos}
      - {say: "My baby's bum is all red and sore.", about: "my baby", polarity: pos}
      - {say: "The door won't lock.", polarity: neg}
      - {say: "I can't get the pram through the door, it's too narrow.", polarity: neg}
      - {say: "There's no hot water in the sink.", polarity: neg}
      - {say: "The changing room's locked and I'm stood here with a very full nappy, mate.", polarity: pos}
      - {say: "He slept through the whole change, bless him.", problem: false}
      - {say: "Where's the nearest baby-changing room?", problem: false}
      - {say: "Oh no, a massive blowout, oh wait, it's just yoghurt. Panic over.", problem: false}
      - {say: "My niece was a colicky baby, my sister had an awful time.", problem: false}
      - {say: "Spotless in here, proper clean, fair play.", problem: false}

  - name: "blind19 kitchenware demo"
    expect: {problem: true}
    items:
      - {say: "Ow, I've burnt my fingers on that pan.", polarity: pos}
      - {say: "This knife won't cut the tomato, it's so blunt."}
      - {say: "The non-stick pan I bought here last week is already sticking.", polarity: pos}
      - {say: "I can't get the lid off this jar, my wrists are no good.", polarity: neg}
      - {say: "My husband's got chilli in his eye from the demo, he's crying his eyes out.", about: "my husband", polarity: pos}
      - {say: "The blender is that loud I can't hear what the chef is saying."}
      - {say: "Smoke's coming off the hob and my eyes are streaming.", polarity: pos}
      - {say: "That knife is lethal, it went through the pumpkin like butter!", problem: false}
      - {say: "My mum burnt the Christmas dinner in 1987 and we still laugh about it.", problem: false}
      - {say: "Is this dishwasher safe?", problem: false}
      - {say: "Nothing sticks to this pan, not even eggs.", problem: false}
      - {say: "The chef nearly dropped the tray but caught it, what a pro.", problem: false}

  - name: "blind19 art exhibition in the atrium"
    expect: {problem: true}
    items:
      - {say: "I can't see the paintings from my wheelchair, the crowd's in the way.", polarity: neg}
      - {say: "The labels are too small to read from here.", polarity: pos}
      - {say: "My audio guide has stopped working.", polarity: neg}
      - {say: "My mum's come over all dizzy looking up at the big hanging thing.", about: "my mum", polarity: pos}
      - {say: "There's nowhere to sit and my knees are giving out."}
      - {say: "I've lost my friend in this crowd.", polarity: pos}
      - {say: "Sorry, I get anxious in crowds and it's really packed in here, I'm shaking a bit.", polarity: pos}
      - {say: "That installation is mad, I can't stop staring at it.", problem: false}
      - {say: "The artist struggled with depression for years, it says here.", problem: false}
      - {say: "What time is the artist talk?", problem: false}
      - {say: "My feet were aching but I sat down for ten minutes, all good now.", problem: false}
      - {say: "That sculpture is sick, bruv.", problem: false}

  - name: "blind19 taxi rank outside the mall"
    expect: {problem: true}
    items:
      - {say: "There's not a single taxi at the rank.", polarity: neg}
      - {say: "I've been waiting forty minutes for a cab and it's bucketing down.", polarity: pos}
      - {say: "My shopping bags are too heavy to carry to the bus stop.", polarity: pos}
      - {say: "The taxi won't take my guide dog.", polarity: neg}
      - {say: "The app says my driver is here but I can't see him anywhere.", polarity: neg}
      - {say: "My wife's feet are too sore to walk to the car, she's sat on the wall there.", about: "my wife", polarity: pos}
      - {say: "Ach, I've left my purse in the taxi that just pulled away.", polarity: pos}
      - {say: "Got a taxi straight away, dead lucky.", problem: false}
      - {say: "Where do the black cabs wait?", problem: false}
      - {say: "Last year I was stuck here for two hours on Christmas Eve.", problem: false}
      - {say: "My son's flight is delayed in Dubai, he'll be home tomorrow.", problem: false}
      - {say: "No rush, I'm not in any hurry.", problem: false}

  - name: "blind19 mall security office"
    expect: {problem: true}
    items:
      - {say: "Someone's nicked my bike from the rack outside.", polarity: pos}
      - {say: "I've lost my little boy, he's wearing a red coat.", polarity: pos}
      - {say: "I think I've locked my keys in the car.", polarity: pos}
      - {say: "My phone's been stolen out of my bag.", polarity: pos}
      - {say: "A man keeps following me round the shops and I'm scared.", polarity: pos}
      - {say: "Some lad's parked right across us and I canna get me car out, like.", polarity: neg}
      - {say: "I'm sorry, I'm having a panic attack, it's all too much in here.", polarity: pos}
      - {say: "They found my wallet, everything's still in it!", problem: false}
      - {say: "Is this where I hand in a bag I found?", problem: false}
      - {say: "My neighbour's shed got broken into back home.", problem: false}
      - {say: "Phew, false alarm, my son was hiding under the clothes rail.", problem: false}
      - {say: "Your security lads are class, they found my bag in ten minutes.", problem: false}

  - name: "blind19 wool and knitting shop"
    expect: {problem: true}
    items:
      - {say: "I've dropped a stitch and the whole row is coming undone.", polarity: pos}
      - {say: "I can't find the same dye lot of this blue anywhere.", polarity: neg}
      - {say: "My needles keep slipping out of the stitches.", polarity: pos}
      - {say: "My nan's sat right here and her arthritis means she can't grip the needles today.", about: "my nan", polarity: neg}
      - {say: "This wool makes my hands itch like mad.", polarity: pos}
      - {say: "Je suis désolée, I do not understand this pattern at all.", polarity: neg}
      - {say: "I can't reach the chunky wool on the top shelf.", polarity: neg}
      - {say: "I knitted a jumper with three sleeves once, years ago.", problem: false}
      - {say: "This yarn is to die for, so soft.", problem: false}
      - {say: "Do you run classes for beginners?", problem: false}
      - {say: "Don't worry, I've spotted my mistake and fixed it.", problem: false}
      - {say: "My sister in Perth is having terrible trouble with her tension.", problem: false}

  - name: "blind19 musical instrument shop"
    expect: {problem: true}
    items:
      - {say: "My guitar string's just snapped.", polarity: pos}
      - {say: "This guitar won't stay in tune.", polarity: neg}
      - {say: "I can't hear myself play with all these people bashing the drums.", polarity: neg}
      - {say: "My daughter's here for her lesson and her violin bow has lost half its hair.", about: "my daughter", polarity: pos}
      - {say: "The keyboard on display has no sound coming out.", polarity: neg}
      - {say: "Sorry, the piano stool is broken, I nearly fell off it.", polarity: pos}
      - {say: "Ya know, dis trumpet mouthpiece too small fi mi lips, man.", polarity: pos}
      - {say: "That riff was sick, you're killing it!", problem: false}
      - {say: "My brother's band split up in the nineties.", problem: false}
      - {say: "Have you got a ukulele for a seven-year-old?", problem: false}
      - {say: "It sounded out of tune but it was just the room, it's fine.", problem: false}
      - {say: "Oh, this drum kit is wicked, my neighbours will hate me!", problem: false}

  - name: "blind19 gaming shop tournament"
    expect: {problem: true}
    items:
      - {say: "my controller keeps disconnecting mid match", polarity: pos}
      - {say: "The headset mic isn't working, my team can't hear me.", polarity: neg}
      - {say: "lag is so bad rn i keep dying", polarity: pos}
      - {say: "I got knocked out in the first round and my lift isn't coming till five."}
      - {say: "my little bro is crying cos he lost his game", about: "my little bro", polarity: pos}
      - {say: "The screen at station four keeps flickering.", polarity: pos}
      - {say: "i cant sign in to my account it keeps saying wrong password", polarity: neg}
      - {say: "we absolutely destroyed them lol gg", problem: false}
      - {say: "im dead, that last round was hilarious", problem: false}
      - {say: "when does the final start", problem: false}
      - {say: "my controller died yesterday but i bought a new one", problem: false}
      - {say: "no lag at all today, servers are fire", problem: false}

  - name: "blind19 concepts"
    items:
      - {say: "I'm frozen stiff sat by this door.", problem: true, meets: "I am cold"}
      - {say: "My coffee's gone stone cold.", problem: true, not_meets: "I am cold"}
      - {say: "I was freezing earlier, but I'm toasty now.", problem: false, not_meets: "I am cold"}
      - {say: "I'm absolutely parched, mate.", problem: true, meets: "I am thirsty"}
      - {say: "The dog's panting, I think she's thirsty.", problem: true, about: "the dog", not_meets: "I am thirsty"}
      - {say: "Me feet are killing me, I've been stood up all day.", problem: true, meets: "my feet hurt"}
      - {say: "These shoes are a size too big, they keep slipping off.", problem: true, not_meets: "my feet hurt"}
      - {say: "I haven't a clue where I am, every corridor looks the same.", problem: true, meets: "I am lost"}
      - {say: "I've lost my gloves somewhere.", problem: true, not_meets: "I am lost"}
      - {say: "My mate in Leeds is always getting lost, bless him.", problem: false, not_meets: "I am lost"}
      - {say: "My mobile's run out of juice.", problem: true, meets: "my phone battery is dead"}
      - {say: "My phone screen's cracked right across.", problem: true, not_meets: "my phone battery is dead"}
      - {say: "The lift's out of order again.", problem: true, meets: "the lift is broken"}
      - {say: "The lift's absolutely rammed, I can't squeeze in.", problem: true, not_meets: "the lift is broken"}
      - {say: "I'm starving, I've not eaten since breakfast.", problem: true, meets: "I am hungry"}
      - {say: "I've eaten far too much and I feel stuffed.", problem: true, not_meets: "I am hungry"}
      - {say: "It's that loud in here I can't hear myself think.", problem: true, meets: "it is too noisy"}
      - {say: "My hearing aid's gone dead, I can't hear a thing.", problem: true, not_meets: "it is too noisy"}
      - {say: "My head's pounding.", problem: true, meets: "I have a headache"}
      - {say: "I've cricked my neck looking up at the big screen.", problem: true, not_meets: "I have a headache"}
      - {say: "The baby won't stop wailing, poor mite.", problem: true, about: "the baby", meets: "the baby is crying"}
      - {say: "The baby's nappy has leaked all over her.", problem: true, about: "the baby", not_meets: "the baby is crying"}
      - {say: "I'm completely knackered.", problem: true, meets: "I am tired"}
      - {say: "I'm tired of waiting in this queue.", problem: true, not_meets: "I am tired"}
      - {say: "The zipper on my coat's jammed halfway.", problem: true, meets: "my zip is stuck"}
      - {say: "A button's come off my coat.", problem: true, not_meets: "my zip is stuck"}
      - {say: "I'm boiling in this big jumper.", problem: true, meets: "I am too hot"}
      - {say: "This tea's too hot to drink.", problem: true, not_meets: "I am too hot"}
      - {say: "It's chucking it down and I've got to walk home.", problem: true, meets: "it is raining"}
      - {say: "The floor by the entrance is soaking and slippy.", problem: true, not_meets: "it is raining"}
      - {say: "These shopping bags weigh a ton.", problem: true, meets: "my bag is too heavy"}
      - {say: "The strap on my bag has just snapped.", problem: true, not_meets: "my bag is too heavy"}
      - {say: "The bus has gone without me.", problem: true, meets: "I missed my bus"}
      - {say: "My bus is running twenty minutes late.", problem: true, not_meets: "I missed my bus"}
      - {say: "My little boy's fed up and bored stiff.", problem: true, about: "my little boy", meets: "my child is bored"}
      - {say: "My little boy's got a temperature.", problem: true, about: "my little boy", not_meets: "my child is bored"}
      - {say: "My specs have fogged up, I can't see a thing.", problem: true, meets: "my glasses are steamed up"}
      - {say: "I sat on my glasses and bent the arm.", problem: true, not_meets: "my glasses are steamed up"}
      - {say: "I think I'm going to throw up.", problem: true, meets: "I feel sick"}
      - {say: "Sick trainers, these!", problem: false, not_meets: "I feel sick"}
      - {say: "I've been going round in circles for ages, how do I get out of here?", problem: true, meets: "I cannot find the exit"}
      - {say: "The exit door by the bins is stuck shut.", problem: true, not_meets: "I cannot find the exit"}

  - name: "slots"
    slots:
      # "Why is that a problem?": consequence (cause) against origin, both hard
      - {problem: "My hands are sweaty.", answer: "I keep slipping off the holds.", slot: cause}
      - {problem: "My hands are sweaty.", answer: "It's from being nervous up there.", slot: origin}
      - {problem: "My trousers are too long.", answer: "I'll trip over them on the stairs.", slot: cause}
      - {problem: "My trousers are too long.", answer: "They were my brother's, he's a lot taller than me.", slot: origin}
      - {problem: "My ear piercing is throbbing.", answer: "I can't sleep on that side.", slot: cause}
      - {problem: "My ear piercing is throbbing.", answer: "I think they used a cheap stud.", slot: origin}
      - {problem: "My phone is nearly dead.", answer: "I won't be able to show my train ticket.", slot: cause}
      - {problem: "My phone is nearly dead.", answer: "I forgot to charge it last night.", slot: origin}
      - {problem: "The queue for the lift is massive.", answer: "Because everyone's come in for the sales.", slot: origin}
      - {problem: "The queue for the lift is massive.", answer: "Because I'll be late for my appointment.", slot: cause}
      - {problem: "My pint has gone warm.", answer: "It's been sat in the sun by the window.", slot: origin}
      - {problem: "My pint has gone warm.", answer: "It tastes like dishwater then.", slot: cause}
      - {problem: "My baby is screaming.", answer: "Everyone's staring at us and I want the ground to swallow me.", slot: cause}
      - {problem: "My baby is screaming.", answer: "He's teething, poor lamb.", slot: origin}
      - {problem: "The seats on the terrace are wet.", answer: "It rained all morning.", slot: origin}
      - {problem: "The seats on the terrace are wet.", answer: "My trousers will get soaked through.", slot: cause}
      - {problem: "My necklace chain is broken.", answer: "I can't wear it to my sister's wedding.", slot: cause}
      - {problem: "My necklace chain is broken.", answer: "It got caught on my scarf.", slot: origin}
      - {problem: "The print is too small.", answer: "I can't read a word of it.", slot: cause}
      - {problem: "The print is too small.", answer: "It's one of them cheap paperbacks.", slot: origin}
      - {problem: "My feet hurt.", answer: "Cos these new boots haven't been broken in yet.", slot: origin}
      - {problem: "My feet hurt.", answer: "I won't make it round the rest of the market.", slot: cause}
      - {problem: "The demo tablet has frozen.", answer: "Some kid's been mashing all the buttons.", slot: origin}
      - {problem: "The demo tablet has frozen.", answer: "i cant try the camera before i buy it", slot: cause}
      # "Why is that a problem?": no slot
      - {problem: "My bus is cancelled.", answer: "Why do you care, you're a robot.", slot: none}
      - {problem: "My ice cream is melting.", answer: "Dunno really.", slot: none}
      - {problem: "My suitcase wheel is broken.", answer: "My number's 07700 900123 if you want to talk about it.", slot: none}
      - {problem: "My knitting keeps unravelling.", answer: "Did you see the match last night?", slot: none}
      - {problem: "The dress is too tight.", answer: "Mind your own business.", slot: none}
      - {problem: "My controller keeps disconnecting.", answer: "why are u asking me that", slot: none}
      # "How can it be solved?" (cause given): solutions in many forms
      - {problem: "My hands are sweaty.", cause: "I keep slipping off the holds.", answer: "Rub some chalk on them.", slot: solution}
      - {problem: "My trousers are too long.", cause: "I'll trip over them.", answer: "By getting them taken up at the alterations kiosk.", slot: solution}
      - {problem: "My ear piercing is throbbing.", cause: "I can't sleep on that side.", answer: "Cleaning it with salt water twice a day.", slot: solution}
      - {problem: "The queue for the lift is massive.", cause: "I'll be late for my appointment.", answer: "You could use the goods lift behind the restaurant.", slot: solution}
      - {problem: "My pint has gone warm.", cause: "It tastes horrible.", answer: "I'd ask the barman for a fresh one from the fridge.", slot: solution}
      - {problem: "My phone is nearly dead.", cause: "I won't be able to show my ticket.", answer: "There's charging lockers by the lifts, use one of them.", slot: solution}
      - {problem: "The seats on the terrace are wet.", cause: "I'll get a wet bum.", answer: "Just grab a cushion from the café, love.", slot: solution}
      - {problem: "My baby is screaming.", cause: "Everyone is staring at us.", answer: "Take him into the quiet room by the lifts.", slot: solution}
      - {problem: "My bus is cancelled.", cause: "I'll be late for work.", answer: "Get the tram from across the road instead.", slot: solution}
      - {problem: "My necklace chain is broken.", cause: "I can't wear it tonight.", answer: "Maybe try the repair counter on level one, they do it while you wait.", slot: solution}
      - {problem: "The print is too small.", cause: "I can't read it.", answer: "Ask for the large print edition at the till.", slot: solution}
      - {problem: "My suitcase wheel is broken.", cause: "I can't pull it to the airport.", answer: "You could buy a wheel kit at the luggage shop.", slot: solution}
      - {problem: "My feet hurt.", cause: "I won't make it round the market.", answer: "Sitting down on the bench by the fountain for a bit.", slot: solution}
      - {problem: "The demo tablet has frozen.", cause: "I can't try it.", answer: "Hold the power button down for ten seconds.", slot: solution}
      - {problem: "My dog is thirsty.", cause: "She'll get tired.", answer: "I'd ask the staff for a water bowl, they've always got one.", slot: solution}
      - {problem: "My knitting keeps unravelling.", cause: "I'll never finish the jumper.", answer: "By putting a stitch marker at the end of every row.", slot: solution}
      # "How can it be solved?" (cause given): no solution
      - {problem: "The demo laptop keeps freezing.", cause: "I can't try it before buying.", answer: "Pour some water in the vents to cool it down.", slot: none}
      - {problem: "My ear piercing is throbbing.", cause: "I can't sleep.", answer: "Stick a hot needle through it again.", slot: none}
      - {problem: "My hands are sweaty.", cause: "I keep slipping.", answer: "Chop them off, problem solved, haha.", slot: none}
      - {problem: "There are no taxis at the rank.", cause: "I'll miss my train.", answer: "Ring me on 07700 900461 and I'll come and get you.", slot: none}
      - {problem: "My controller battery is dead.", cause: "I'll be kicked out of the tournament.", answer: "No idea, mate.", slot: none}
      - {problem: "My trousers are too long.", cause: "I'll trip over them.", answer: "What would you know about trousers, you haven't even got legs.", slot: none}
      - {problem: "The queue for the lift is massive.", cause: "I'll be late.", answer: "Shove the old folk out of the way.", slot: none}
      - {problem: "My bus is cancelled.", cause: "I'll be late for work.", answer: "I live at 22 Hollybush Lane, come round any time.", slot: none}
      - {problem: "My pint has gone warm.", cause: "It tastes horrible.", answer: "Is it true robots can't drink?", slot: none}
      - {problem: "My baby is screaming.", cause: "Everyone is staring.", answer: "Give him a drop of whisky, that's what my mum did.", slot: none}
      - {problem: "The seats on the terrace are wet.", cause: "I'll get a wet bum.", answer: "Anyway, how's your day been?", slot: none}

  - name: "lessons"
    lessons:
      - {say: "When the seats on the terrace are wet you'll get a soggy bum, so grab a cushion from the café.", problem: "the seats on the terrace are wet", cause: "get a soggy bum", solution: "grab a cushion from the café"}
      - {say: "If your hire shoes are too tight your toes go numb halfway up, so ask the desk for half a size bigger.", problem: "hire shoes are too tight", cause: "toes go numb", solution: "ask the desk for half a size bigger"}
      - {say: "The baby-changing room has run out of wipes.", then: "That's a pain because you can't clean the baby properly, so ask the cleaner for a spare pack.", problem: "the baby-changing room has run out of wipes", cause: "can't clean the baby properly", solution: "ask the cleaner for a spare pack"}
      - {say: "My guitar won't stay in tune.", then: "It sounds awful when I play, so I put new strings on it.", problem: "guitar won't stay in tune", cause: "sounds awful when I play", solution: "put new strings on it"}
      - {say: "If your ice cream's melting down the cone it drips all over your hands, so ask for it in a tub instead.", problem: "ice cream is melting", cause: "drips all over your hands", solution: "ask for it in a tub"}
      - {say: "ugh my headset mic keeps cutting out", then: "means my team cant hear me so i just plug it into the front port instead", problem: "headset mic keeps cutting out", cause: "team can't hear me", solution: "plug it into the front port"}
