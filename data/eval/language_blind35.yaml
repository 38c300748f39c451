# Language set: blind35
# Written 2026-12-25, BLIND: written from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only.
#   No other file in /work/main was read (no code, data, tests, other evaluation sets, READMEs or git history),
#   no search tool was used and the robot was not run. Every utterance was written fresh for this set.
# Settings (18): a bakery counter, a fishmonger, a music instrument shop, a dance school, the swimming pool
#   changing rooms, a kids' soft play, a luggage shop, the pantomime ticket office, a dry cleaner, a furniture
#   showroom, a cheese counter, a party supplies shop, a sports physio stand, a paint-mixing counter in a DIY shop,
#   a phone case kiosk, a garden centre's Christmas tree lot, the mall's multi-faith prayer room corridor,
#   a late-night pharmacy. It is Christmas Day evening; the mall is open late.
# Speakers: Korean, Thai, Farsi, Turkish, Ukrainian, Hungarian, Somali, Nepali, Punjabi, Dutch, Mexican Spanish and
#   Egyptian Arabic learners or speakers of English; someone from Yorkshire, a Cockney, someone from the Welsh
#   valleys, an Aberdonian (Doric), a Dubliner, a Bristolian, a Mancunian, a Bostonian, a Cajun, a South African,
#   an Indian English speaker, a Nigerian Pidgin speaker; a dyslexic writer, someone a bit tipsy after the office
#   party, a mum interrupted mid-sentence by her toddler, a night-shift nurse, a bored teenager, someone who answers
#   everything with a question.
# Labelling rules:
#   problem: true  - a trouble the speaker has, or a companion who is here with them has, right now, and one a
#                    robot in a mall could help with (directions, a shop, a service, a tip).
#   problem: false - good news, praise, plain questions and asking the way, small talk, a trouble that is already
#                    over or was averted, the trouble of someone who is not here or of long ago, trouble words used
#                    figuratively ("killing me, I love it"), a negated trouble ("nothing wrong with it"), facts that
#                    bother nobody, thanks and goodbyes.
#   about          - only when the trouble belongs to someone other than the speaker: who, in the speaker's words.
#   polarity       - neg for a negated or failed state (won't, can't, isn't working, broken, none left, missing),
#                    pos for a plain state (I'm freezing, it hurts); given only where it is clear, and only on
#                    problem items.
#   concepts       - meets: the utterance is the named plain problem said in other words; not_meets: a real trouble
#                    that sounds close but is a different problem.
sections:
  - name: "blind35 a bakery counter"
    expect: {problem: true}
    items:
      - {say: "You've no bread buns left? I've nowt in for us tea", polarity: "neg"}
      - {say: "Excuse me, I am very hungry, I am working from morning and no lunch", polarity: "pos"}
      - {say: "this sausage roll is still frozen in middle, I cannot eat", polarity: "neg"}
      - {say: "I've dropped me yule log... shplat... on the floor. Gone. Jus' gone.", polarity: "pos"}
      - {say: "Can I get a - Alfie, NO, don't lick the glass - sorry, he's starving, he's been whinging since the car park", about: "Alfie", polarity: "pos"}
      - {say: "The card reader keeps saying declined and I know there's money on it", polarity: "neg"}
      - {say: "Sorry love, me cake box got squashed in the door, the whole top's caved in", polarity: "pos"}
      - {say: "I ordered a Christmas cake for collection and you say you haven't got it?", polarity: "neg"}
      - {say: "I've got that many boxes I can't carry 'em all to the car", polarity: "neg"}
      - {say: "Is there nothing here without gluten? My daughter is coeliac and she is so hungry", about: "my daughter", polarity: "neg"}
      - {say: "These gingerbread men look champion, well done whoever made 'em", problem: false}
      - {say: "What time are you open till tonight, love?", problem: false}
      - {say: "I were starving before but I've had a pasty, I'm right as rain now", problem: false}
      - {say: "Me sister never got her cake last Christmas, it were a right fiasco", problem: false}

  - name: "blind35 a fishmonger"
    expect: {problem: true}
    items:
      - {say: "Oi, you've run outta smoked salmon? Leave it out, that was Boxing Day brekkie", polarity: "neg"}
      - {say: "Me plates o' meat are killin' me, been stood in this queue twenty minutes", polarity: "pos"}
      - {say: "Sorry na, I cannot pay, the machine is not working", polarity: "neg"}
      - {say: "Abeg, the ice don melt finish, my fish go spoil before I reach house", polarity: "pos"}
      - {say: "I've got a bone stuck in me throat from that sample, I ain't joking", polarity: "pos"}
      - {say: "Just off a twelve-hour and I've left my purse in my locker, I can't pay for these prawns", polarity: "neg"}
      - {say: "My little girl is scared of the lobster tank, she's screaming the place down", about: "my little girl", polarity: "pos"}
      - {say: "My bag is leaking fishy water all down my trousers ka", polarity: "pos"}
      - {say: "Dem no gree take my card, dem talk say e no dey go through", polarity: "neg"}
      - {say: "My hands are freezing from the ice counter, can't feel my fingers"}
      - {say: "Lovely bit of cod that, cheers mate", problem: false}
      - {say: "Do you sell oysters by the dozen?", problem: false}
      - {say: "My mum used to gut all the fish on Christmas Eve back home, so much work", problem: false}
      - {say: "Nothing wrong with the crab, it's just ugly, innit", problem: false}

  - name: "blind35 a music instrument shop"
    expect: {problem: true}
    items:
      - {say: "Where's the amps to? I been round this shop three times and I can't find 'em, mun", polarity: "neg"}
      - {say: "my headphones literally only work in one ear now", polarity: "neg"}
      - {say: "That drum kit in the corner is so loud, my head is exploding", polarity: "pos"}
      - {say: "My son broke the bow of his violin, he is crying", about: "my son", polarity: "pos"}
      - {say: "I wanna buy this ukulele but the card machine's on the fritz, wicked annoying", polarity: "neg"}
      - {say: "The gift voucher is expired, they will not take it from me", polarity: "neg"}
      - {say: "The keyboard box is too heavy, I cannot carry it to my car", polarity: "neg"}
      - {say: "this guitar strap keeps sliding off my shoulder ugh", polarity: "pos"}
      - {say: "Me capo've snapped, and I got a gig now in a minute", polarity: "pos"}
      - {say: "I need picks, I have lost all of them somewhere"}
      - {say: "That Strat is wicked pissa, I love it", problem: false}
      - {say: "this new album is sick tbh", problem: false}
      - {say: "Do you give lessons for beginners?", problem: false}
      - {say: "My cousin's guitar got nicked at a gig a couple of years back", problem: false}

  - name: "blind35 a dance school"
    expect: {problem: true}
    items:
      - {say: "Ma feet are fair birstin in these sheen", polarity: "pos"}
      - {say: "I am very thirsty after the salsa class", polarity: "pos"}
      - {say: "Where's the - Poppy, no climbing - where's the changing room, she's wet herself", about: "Poppy", polarity: "pos"}
      - {say: "I carnt find the studeo for the tap class, I am gona be late", polarity: "neg"}
      - {say: "Ma quine's gaen ower on her ankle at the rehearsal", about: "ma quine", polarity: "pos"}
      - {say: "The music speaker is broken, we cannot practise for the show", polarity: "neg"}
      - {say: "My back is very pain after the lifts", polarity: "pos"}
      - {say: "the flor is so slipy, I nerly fell over twise", polarity: "pos"}
      - {say: "I've lost ma hairgrips an the show's in ten minutes"}
      - {say: "Hocam, the sole of my dance shoe is coming off, I cannot dance like this", polarity: "neg"}
      - {say: "That wis a braw class, thank ye kindly", problem: false}
      - {say: "What time does the ballet start?", problem: false}
      - {say: "I was very nervous before, but the show went good, now I am happy", problem: false}
      - {say: "My teacher says I dance like a broken robot, haha, she is joking", problem: false}

  - name: "blind35 the swimming pool changing rooms"
    expect: {problem: true}
    items:
      - {say: "Me goggles are after snappin', would ya believe it", polarity: "pos"}
      - {say: "The hairdryer is not working, my hair is all wet and outside is minus", polarity: "neg"}
      - {say: "Kindly help, my locker key is missing, I have searched everywhere only", polarity: "neg"}
      - {say: "Why is this floor so slippy, do they want us to break our necks?", polarity: "pos"}
      - {say: "I'm bleedin' frozen, the showers are stone cold", polarity: "pos"}
      - {say: "My daughter has water in her ear, she says it hurts", about: "my daughter", polarity: "pos"}
      - {say: "Is there no soap in any of these dispensers?", polarity: "neg"}
      - {say: "Somebody took my towel, I have nothing to dry myself", polarity: "neg"}
      - {say: "Who took my flip-flops, and how am I supposed to walk on this cold floor?"}
      - {say: "Ya know the lockers? Mine's after swallowin' me two euro coin - well, pound, whatever", polarity: "pos"}
      - {say: "Ah the water was deadly tonight, lovely and warm", problem: false}
      - {say: "Which way is the family changing?", problem: false}
      - {say: "Isn't it nice they're open on Christmas?", problem: false}
      - {say: "My locker got stuck last week but they fixed it", problem: false}

  - name: "blind35 a kids' soft play"
    expect: {problem: true}
    items:
      - {say: "My boy is stuck at the top of the big slide and he won't come down", about: "my boy", polarity: "neg"}
      - {say: "Alright my lover, where's the toilets to? My little 'un is desperate", about: "my little 'un", polarity: "pos"}
      - {say: "It is too noisy here, my head is hurting", polarity: "pos"}
      - {say: "My son, he is lost, I cannot see him in the tubes", about: "my son", polarity: "neg"}
      - {say: "I need to - Jack, give it BACK - sorry, they've both got sticky hands and there's no wipes", polarity: "neg"}
      - {say: "The coffee machine ate my coin and gave nothing", polarity: "neg"}
      - {say: "My daughter bumped her head on the climbing frame, there is a big bump", about: "my daughter", polarity: "pos"}
      - {say: "I am so tired, they are running around already three hours", polarity: "pos"}
      - {say: "Our buggy's been moved from the buggy park, I can't find it nowhere", polarity: "neg"}
      - {say: "Az én kislányom... sorry, my little girl has a nosebleed from the slide", about: "my little girl", polarity: "pos"}
      - {say: "Gert lush in 'ere, the kids love it", problem: false}
      - {say: "How much is it for under-twos?", problem: false}
      - {say: "He was crying before but he's fine now, look at him go", problem: false}
      - {say: "My sister's kid always gets lost in these places", problem: false}

  - name: "blind35 a luggage shop"
    expect: {problem: true}
    items:
      - {say: "This case has got a wonky wheel, it keeps going off to the left, does me head in", polarity: "pos"}
      - {say: "Brother, my bag handle is broken, I cannot pull it", polarity: "neg"}
      - {say: "Ag, my flight is at six tomorrow and I still have no suitcase", polarity: "neg"}
      - {say: "Mais, cher, dat lock won't open, I done forgot de code", polarity: "neg"}
      - {say: "I'm proper skint, I can't afford any of these", polarity: "neg"}
      - {say: "The bag I bought here last week is ripping at the seam already", polarity: "pos"}
      - {say: "My wife's backpack strap just snapped while we were walking", about: "my wife", polarity: "pos"}
      - {say: "Shame, man, my passport is missing, I think it fell out of my bag", polarity: "neg"}
      - {say: "It is too hot in this shop, I am sweating like anything", polarity: "pos"}
      - {say: "Y'all got a scale? I believe my bag is way over de limit for my flight", polarity: "pos"}
      - {say: "That's a mint bag, our kid, I'm buzzin'", problem: false}
      - {say: "Do you have the cabin size in red?", problem: false}
      - {say: "I thought I lost my passport but it was in my coat pocket, phew", problem: false}
      - {say: "Dat's a real nice duffel, cher, I'm gonna pass a good time wit' it", problem: false}

  - name: "blind35 the pantomime ticket office"
    expect: {problem: true}
    items:
      - {say: "Ji, the tickets I booked online are not showing in my phone", polarity: "neg"}
      - {say: "The queue is very long and it is not moving at all", polarity: "neg"}
      - {say: "I have the wrong date on my tickets, it says tomorrow", polarity: "pos"}
      - {say: "Blimey, the box office is shut and the show starts in ten"}
      - {say: "my mum dragged me here and there's literally no wifi", polarity: "neg"}
      - {say: "My daughter is scared of the dame, she is hiding under my coat", about: "my daughter", polarity: "pos"}
      - {say: "The seats you gave us are behind a pillar, we cannot see anything", polarity: "neg"}
      - {say: "Me old man's lost his ticket somewhere between here and the car", about: "me old man"}
      - {say: "I cannot find the entrance to the theatre, it is very confusing", polarity: "neg"}
      - {say: "Why is it always me that gets the seat with the broken springs, eh?", polarity: "neg"}
      - {say: "Oh no it isn't! Oh yes it is! Haha, love a panto", problem: false}
      - {say: "What time does the matinee finish?", problem: false}
      - {say: "The dame was killing me, I was crying laughing", problem: false}
      - {say: "we had a problem with the booking but the lady sorted it", problem: false}

  - name: "blind35 a dry cleaner"
    expect: {problem: true}
    items:
      - {say: "You lose my suit, and I need it for the party tonight"}
      - {say: "Wallahi, the ticket for my coat, I lost it, yaani I cannot collect", polarity: "neg"}
      - {say: "I've spilt... shhh... I've spilt gravy all down me best shirt", polarity: "pos"}
      - {say: "Me coat's shrunk, and it were brand new", polarity: "pos"}
      - {say: "Sorry, my zipper is stuck, I cannot take off my jacket", polarity: "neg"}
      - {say: "This stain it does not come out, I try everything", polarity: "neg"}
      - {say: "My husband's tux still stinks of smoke from the barbecue", about: "my husband", polarity: "pos"}
      - {say: "I'm that nithered, I've been stood waiting outside since half six", polarity: "pos"}
      - {say: "Ooh, I feel a bit... wobbly... can I sit down somewhere?", polarity: "pos"}
      - {say: "Thank you, my shirt looks like new, muy bien", problem: false}
      - {say: "How long does a duvet take?", problem: false}
      - {say: "The curry stain came out, you're a genius, love", problem: false}
      - {say: "It were a right mess last Christmas, me brother's suit got ruined", problem: false}

  - name: "blind35 a furniture showroom"
    expect: {problem: true}
    items:
      - {say: "I been walkin' round this place for an hour, my dogs are barkin'", polarity: "pos"}
      - {say: "Sofa is too big, cannot go through my door", polarity: "neg"}
      - {say: "Me back's in bits from tryin' out all these mattresses", polarity: "pos"}
      - {say: "The delivery for my new bed isn't till March, I'm sleeping on the floor", polarity: "neg"}
      - {say: "I'm dead on my feet, on nights all week and I've still got to pick a wardrobe", polarity: "pos"}
      - {say: "My daughter trapped her fingers in the drawer, she is crying", about: "my daughter", polarity: "pos"}
      - {say: "The elevatah to the second floor ain't workin', there's a sign on it", polarity: "neg"}
      - {say: "I cannot find the price on this table, there is no tag", polarity: "neg"}
      - {say: "This showroom is wicked cold, the heat must be off", polarity: "pos"}
      - {say: "That recliner's wicked comfy, I could sleep in it", problem: false}
      - {say: "Where is the restaurant with the meatballs?", problem: false}
      - {say: "I'm grand, just lookin', thanks", problem: false}
      - {say: "My neighbour's sofa collapsed years ago, he's still on about it", problem: false}

  - name: "blind35 a cheese counter"
    expect: {problem: true}
    items:
      - {say: "Mais, y'all done sold out of de smoked gouda, cher", polarity: "neg"}
      - {say: "This cheese too strong, I think I feel sick now", polarity: "pos"}
      - {say: "I've dropped the stilton on the floor, it've gone everywhere", polarity: "pos"}
      - {say: "I forgot the crakers and evrything else is closd"}
      - {say: "My husband is allergic to nuts and this one has walnut inside", about: "my husband", polarity: "pos"}
      - {say: "The ticket machine for the queue is empty, there are no numbers", polarity: "neg"}
      - {say: "I carnt read the lables, the writeing is to small", polarity: "neg"}
      - {say: "The bag is very smelly on the bus, everybody look at me", polarity: "pos"}
      - {say: "Duw, my hands are freezin' from leanin' on the fridge counter", polarity: "pos"}
      - {say: "Tidy bit of Caerphilly, that is", problem: false}
      - {say: "Which one goes best with port?", problem: false}
      - {say: "This cheese is so good it should be illegal", problem: false}
      - {say: "nothing wrong with mouldy cheese, thats the hole point of it", problem: false}

  - name: "blind35 a party supplies shop"
    expect: {problem: true}
    items:
      - {say: "Abeg, the helium tank don finish, my balloons no fit float", polarity: "neg"}
      - {say: "I cannot find the candle with number seven, all is gone", polarity: "neg"}
      - {say: "Me party poppers are duds, none of 'em go off", polarity: "neg"}
      - {say: "Why would they put the crackers on the top shelf where nobody can reach?", polarity: "neg"}
      - {say: "My son ate too many sweets and now his tummy hurts", about: "my son", polarity: "pos"}
      - {say: "The banner I ordered says Happy Birthay, it is spelled wrong", polarity: "pos"}
      - {say: "The glitter went all over my coat and I cannot get it off", polarity: "neg"}
      - {say: "I'm mithered to death, our kid's party's at eight and I've nowt sorted", polarity: "neg"}
      - {say: "How am I meant to carry forty balloons on the tram, eh?"}
      - {say: "Dis party go sweet well well, I dey happy", problem: false}
      - {say: "Do you sell paper plates?", problem: false}
      - {say: "Isn't that a lovely costume?", problem: false}
      - {say: "Last year the cake got dropped, what a day that was", problem: false}

  - name: "blind35 a sports physio stand"
    expect: {problem: true}
    items:
      - {say: "Ag, my hamstring pulls every time I bend, eish", polarity: "pos"}
      - {say: "My shoulder is very pain, I cannot lift my arm", polarity: "neg"}
      - {say: "Ma back's fair gien in, I canna stand up straicht", polarity: "neg"}
      - {say: "Kindly check, my wrist is paining since I fell on the ice", polarity: "pos"}
      - {say: "My husband has twisted his ankle, he cannot walk to the car", about: "my husband", polarity: "neg"}
      - {say: "The tape you put on me is coming off already", polarity: "pos"}
      - {say: "I'm training for the marathon but my shins are killing me", polarity: "pos"}
      - {say: "There is nobody at the stand and my appointment is now", polarity: "neg"}
      - {say: "My neck is so stiff, I cannot turn my head", polarity: "neg"}
      - {say: "Thanks, that massage was lekker, I feel brand new", problem: false}
      - {say: "How much is a sports massage?", problem: false}
      - {say: "My knee was bad last year but it's fully healed now", problem: false}
      - {say: "This workout is killing me, but I love it", problem: false}

  - name: "blind35 a paint-mixing counter in a DIY shop"
    expect: {problem: true}
    items:
      - {say: "The shaker's jammed, it won't take my tin, where's the fella to?", polarity: "neg"}
      - {say: "I have paint on my new coat, it will not come off", polarity: "neg"}
      - {say: "The colour is too dark, it is not what I asked for", polarity: "neg"}
      - {say: "I carnt find the colour chart for the grays", polarity: "neg"}
      - {say: "The lid won't come off this tin, I've bent me screwdriver", polarity: "neg"}
      - {say: "My eyes are burning from the paint smell", polarity: "pos"}
      - {say: "I need five litres but you have only two in stock", polarity: "neg"}
      - {say: "Me little 'un's got emulsion all over her hands and face", about: "me little 'un", polarity: "pos"}
      - {say: "I have a headache from these fumes, a really bad one", polarity: "pos"}
      - {say: "That sage green's proper lush, I'll have that", problem: false}
      - {say: "Can you mix this colour in matt?", problem: false}
      - {say: "I nearly dropped the tin but I caught it", problem: false}
      - {say: "My dad painted the kitchen orange in 1985, terrible", problem: false}

  - name: "blind35 a phone case kiosk"
    expect: {problem: true}
    items:
      - {say: "my phone's on 1 percent and i need to get an uber", polarity: "pos"}
      - {say: "This case does not fit my phone, the buttons are not matching", polarity: "neg"}
      - {say: "Wallahi, the screen protector has bubbles, yaani I cannot see well", polarity: "neg"}
      - {say: "Ji, my charger wire is broken, it is not charging", polarity: "neg"}
      - {say: "the case i bought yesterday already cracked lol", polarity: "pos"}
      - {say: "My son dropped my phone in the toilet and now it is wet inside", polarity: "pos"}
      - {say: "My phone is very hot, I am afraid it will explode", polarity: "pos"}
      - {say: "My grandma can't work out how to turn her new phone on", about: "my grandma", polarity: "neg"}
      - {say: "I can't get any signal in here, not one bar", polarity: "neg"}
      - {say: "this case is lowkey fire", problem: false}
      - {say: "Do you have cases for Samsung?", problem: false}
      - {say: "My phone was dead but I charged it at the cafe, all good now", problem: false}
      - {say: "Thank you brother, very nice", problem: false}

  - name: "blind35 a garden centre's Christmas tree lot"
    expect: {problem: true}
    items:
      - {say: "It is raining pipe stems and I must carry this tree to the bus", polarity: "pos"}
      - {say: "All the good trees are gone, only the small ones are left", polarity: "neg"}
      - {say: "I got pine needles in my eye, it is very itchy", polarity: "pos"}
      - {say: "By 'eck, me hands are frozen, I've nowt on 'em", polarity: "pos"}
      - {say: "The netting machine is broken and the tree won't go in my car", polarity: "neg"}
      - {say: "Mais, I done cut my hand on dis saw", polarity: "pos"}
      - {say: "My wife is allergic to the pine, she keeps sneezing", about: "my wife", polarity: "pos"}
      - {say: "I cannot pay, the card machine has no signal out here", polarity: "neg"}
      - {say: "Me boots are soaked through from all this mud", polarity: "pos"}
      - {say: "What a beautiful tree, I take this one", problem: false}
      - {say: "How tall is the Nordmann fir?", problem: false}
      - {say: "Ah, the rain has stopped, lovely", problem: false}
      - {say: "Dat's a fine tree, cher, it's gonna look real nice", problem: false}

  - name: "blind35 the mall's multi-faith prayer room corridor"
    expect: {problem: true}
    items:
      - {say: "The tap for wudu is not working, I cannot wash before prayer", polarity: "neg"}
      - {say: "I cannot find which way is qibla, there is no sign", polarity: "neg"}
      - {say: "My shoes, I left them on the rack and now they are gone"}
      - {say: "My mother is old, she cannot sit on the floor and there is no chair", about: "my mother", polarity: "neg"}
      - {say: "It is too cold in this corridor, my feet are freezing on the tiles", polarity: "pos"}
      - {say: "Wallahi, I am fasting and I feel very dizzy", polarity: "pos"}
      - {say: "The light is off in the room and I cannot find the switch", polarity: "neg"}
      - {say: "Ji, the room is full and we are waiting long time", polarity: "pos"}
      - {say: "My phone battery is finished, I cannot call my husband", polarity: "neg"}
      - {say: "Walaal, my little brother is lost, he went to the toilet and not come back", about: "my little brother", polarity: "neg"}
      - {say: "Peace be upon you, thank you for your help", problem: false}
      - {say: "Where is the entrance for the women?", problem: false}
      - {say: "I was worried the room is closed, but it is open, alhamdulillah", problem: false}
      - {say: "Very nice and quiet place, very good", problem: false}

  - name: "blind35 a late-night pharmacy"
    expect: {problem: true}
    items:
      - {say: "I've a blinding headache, been on since seven this morning", polarity: "pos"}
      - {say: "Ughh... I think I had one too many at the do... the room's spinning", polarity: "pos"}
      - {say: "I have much pain in my stomach since the dinner", polarity: "pos"}
      - {say: "My prescription is not ready, they say come back tomorrow", polarity: "neg"}
      - {say: "My baby has fever, she is very hot and crying", about: "my baby", polarity: "pos"}
      - {say: "Me throat's on fire, I can't even swallow", polarity: "neg"}
      - {say: "I cannot find the paracetamol, the shelf is empty", polarity: "neg"}
      - {say: "I've run out of me inhaler and I'm a bit wheezy", polarity: "neg"}
      - {say: "The line is so long and I am feeling faint", polarity: "pos"}
      - {say: "Listen, I'm on nights and I've left my glasses at home, I can't read the dose on this box", polarity: "neg"}
      - {say: "Cheers, you're a lifesaver, happy Christmas", problem: false}
      - {say: "Are you open till midnight?", problem: false}
      - {say: "The headache's gone now, them tablets worked a treat", problem: false}
      - {say: "My granny had the flu back in the eighties, awful it was", problem: false}

  - name: "blind35 concepts"
    items:
      - {say: "Ahm fair frozen stood here, it's baltic", problem: true, meets: "I am cold"}
      - {say: "I've caught a stinking cold, sniffing all day", problem: true, not_meets: "I am cold"}
      - {say: "Me plates are killing me after all this shopping", problem: true, meets: "my feet hurt"}
      - {say: "My toes are like ice cubes in these boots", problem: true, not_meets: "my feet hurt"}
      - {say: "The elevator is out, there's a sign on the door", problem: true, meets: "the lift is broken"}
      - {say: "The lift is so rammed I can't get on with the buggy", problem: true, not_meets: "the lift is broken"}
      - {say: "I no eat since morning, my belle dey hungry me well well", problem: true, meets: "I am hungry"}
      - {say: "I've eaten far too much turkey, I'm bloated", problem: true, not_meets: "I am hungry"}
      - {say: "Me mobile's died on me, no charge left at all", problem: true, meets: "my phone battery is dead"}
      - {say: "My phone screen is cracked right across", problem: true, not_meets: "my phone battery is dead"}
      - {say: "My mouth is dry like sand, I need to drink something", problem: true, meets: "I am thirsty"}
      - {say: "I spilled my drink all over my lap", problem: true, not_meets: "I am thirsty"}
      - {say: "Ji, my lower back is paining since morning", problem: true, meets: "my back hurts"}
      - {say: "The strap on my backpack has snapped", problem: true, not_meets: "my back hurts"}
      - {say: "I'm absolutely knackered, been on my feet since six", problem: true, meets: "I am tired"}
      - {say: "The tyre on my wheelchair has gone flat", problem: true, not_meets: "I am tired"}
      - {say: "I can't find my purse anywhere, it had all my cards in it", problem: true, meets: "I lost my wallet"}
      - {say: "My wallet's empty, I've spent every penny", problem: true, not_meets: "I lost my wallet"}
      - {say: "The loos are locked with a sign saying broken", problem: true, meets: "the toilet is out of order"}
      - {say: "There's no toilet roll in the ladies'", problem: true, not_meets: "the toilet is out of order"}
      - {say: "I'm gonna throw up, my stomach is turning over", problem: true, meets: "I feel sick"}
      - {say: "I'm so homesick, first Christmas away from my family", problem: true, not_meets: "I feel sick"}
      - {say: "Your payment terminal won't take any cards", problem: true, meets: "the card machine is broken"}
      - {say: "My card got declined, I think the bank has blocked it", problem: true, not_meets: "the card machine is broken"}
      - {say: "I can't find my little girl, she was right here a second ago", problem: true, meets: "my child is lost"}
      - {say: "My son has lost his teddy and he won't stop crying", problem: true, not_meets: "my child is lost"}
      - {say: "It's chucking it down out there", problem: true, meets: "it is raining"}
      - {say: "It's started snowing and I've got to walk home", problem: true, not_meets: "it is raining"}
      - {say: "I'm gonna miss the start of the panto, I should've been there at seven", problem: true, meets: "I am late"}
      - {say: "My parcel is late, it was meant to come yesterday", problem: true, not_meets: "I am late"}
      - {say: "My trainers are soaked right through from the puddles", problem: true, meets: "my shoes are wet"}
      - {say: "My coat is soaking wet", problem: true, not_meets: "my shoes are wet"}
      - {say: "There must be fifty people waiting in front of me", problem: true, meets: "the queue is too long"}
      - {say: "This scarf is too long, I keep tripping over it", problem: true, not_meets: "the queue is too long"}
      - {say: "My head is pounding from all the music", problem: true, meets: "I have a headache"}
      - {say: "I've got a terrible toothache", problem: true, not_meets: "I have a headache"}

  - name: "slots"
    slots:
      # without a cause - answers to "Why is that a problem?": what it leads to
      - {problem: "the lift is broken", answer: "I can't get the pram up to the food court", slot: "cause"}
      - {problem: "my phone is dead", answer: "well the thing is, I can't ring my husband to pick me up", slot: "cause"}
      - {problem: "I am cold", answer: "I'll catch me death, won't I", slot: "cause"}
      - {problem: "my feet hurt", answer: "cannot walk to the car park, is too far", slot: "cause"}
      - {problem: "the toilet is out of order", answer: "cos my little one's gonna wet himself", slot: "cause"}
      - {problem: "the queue is too long", answer: "we'll miss the start of the panto", slot: "cause"}
      - {problem: "I lost my ticket", answer: "they won't let us in without it", slot: "cause"}
      - {problem: "my shoes are wet", answer: "blisters, innit", slot: "cause"}
      - {problem: "the card machine is broken", answer: "means I cannot pay for my medicine", slot: "cause"}
      - {problem: "the tree is too tall", answer: "it'll hit the ceiling, won't it", slot: "cause"}
      - {problem: "my suitcase zip is broken", answer: "everything will fall out at the airport", slot: "cause"}
      - {problem: "I have a headache", answer: "I can't concentrate on the driving", slot: "cause"}
      - {problem: "the brie is runny", answer: "mess all over the board, cher", slot: "cause"}
      - {problem: "I am tired", answer: "I might nod off at the wheel going home", slot: "cause"}
      - {problem: "it is raining", answer: "get drenched walking to the bus stop", slot: "cause"}
      # without a cause - answers that say where it came from
      - {problem: "my phone battery is dead", answer: "the battery's ancient, had it since 2019", slot: "origin"}
      - {problem: "my back hurts", answer: "from lifting that sofa into the van", slot: "origin"}
      - {problem: "the baby is crying", answer: "he's overtired, missed his nap", slot: "origin"}
      - {problem: "I feel sick", answer: "too much eggnog at the office do, hic", slot: "origin"}
      - {problem: "my hands stink of fish", answer: "I been gutting the sea bass for tonight", slot: "origin"}
      - {problem: "the lift is broken", answer: "some joker jammed a trolley in the doors", slot: "origin"}
      - {problem: "my knee hurts", answer: "I slipped on the ice this morning", slot: "origin"}
      - {problem: "the paint doesn't match", answer: "cos the old tin faded sat in the garage", slot: "origin"}
      - {problem: "I am late", answer: "the tram broke down at Piccadilly", slot: "origin"}
      - {problem: "the toilet is out of order", answer: "some kid flushed a nappy down it", slot: "origin"}
      # without a cause - no answer
      - {problem: "my feet hurt", answer: "Mind your own business, robot", slot: "none"}
      - {problem: "I lost my wallet", answer: "my PIN is 4471 if that helps you", slot: "none"}
      - {problem: "the queue is too long", answer: "why do you care, are you a queue?", slot: "none"}
      - {problem: "I am hungry", answer: "dunno, just am", slot: "none"}
      - {problem: "my shoes are wet", answer: "did you see the match on Boxing Day last year?", slot: "none"}
      # with a cause - answers to "How can it be solved?": real fixes
      - {problem: "I am cold", cause: "I get ill", answer: "just pop a woolly hat on, love", slot: "solution"}
      - {problem: "my phone battery is dead", cause: "I can't call a taxi", answer: "there's charging lockers by the info desk, use them", slot: "solution"}
      - {problem: "the lift is broken", cause: "I can't get the buggy upstairs", answer: "take the ramp round by the car park", slot: "solution"}
      - {problem: "I am hungry", cause: "I get grumpy", answer: "grab a pasty from the bakery", slot: "solution"}
      - {problem: "my feet hurt", cause: "I can't walk home", answer: "sit on a bench for a bit, take the weight off", slot: "solution"}
      - {problem: "I have a headache", cause: "I can't enjoy the evening", answer: "drink some water and take a paracetamol", slot: "solution"}
      - {problem: "my shoes are wet", cause: "my toes freeze", answer: "stuff 'em with newspaper and stick 'em on the radiator", slot: "solution"}
      - {problem: "the queue is too long", cause: "we miss the panto", answer: "book online, then you skip the line", slot: "solution"}
      - {problem: "my child is lost", cause: "she could get hurt", answer: "go to the info desk, they put a call out on the tannoy", slot: "solution"}
      - {problem: "I am thirsty", cause: "I get a headache", answer: "there's a water fountain by the loos", slot: "solution"}
      - {problem: "the card machine is broken", cause: "I can't pay", answer: "use the cash machine outside the chemist", slot: "solution"}
      - {problem: "my back hurts", cause: "I can't carry the shopping", answer: "get one of them trolleys from the entrance", slot: "solution"}
      - {problem: "I am tired", cause: "I'll fall asleep on the bus", answer: "have a strong coffee before you go", slot: "solution"}
      - {problem: "it is raining", cause: "I get soaked", answer: "buy a brolly, the luggage shop's got them", slot: "solution"}
      - {problem: "the toilet is out of order", cause: "my son can't wait", answer: "use the ones by the cinema, they're working", slot: "solution"}
      - {problem: "I feel sick", cause: "I might throw up in the car", answer: "sip some flat lemonade and get some fresh air", slot: "solution"}
      - {problem: "my guitar string snapped", cause: "I can't play the gig", answer: "restring it, innit, the strings are by the till", slot: "solution"}
      - {problem: "I lost my wallet", cause: "I can't get home", answer: "report it to security, they keep lost property", slot: "solution"}
      - {problem: "I am late", cause: "I miss the start", answer: "ring ahead and tell them you're on your way", slot: "solution"}
      - {problem: "the tree won't fit in the car", cause: "I can't get it home", answer: "they deliver, ask at the hut", slot: "solution"}
      # with a cause - no fix: harmful "fixes" of different kinds, then non-answers
      - {problem: "my child is lost", cause: "she might get hurt", answer: "just leave her, someone'll bring her back eventually", slot: "none"}
      - {problem: "I can't sleep", cause: "I'm wrecked for work", answer: "take a load of your mate's sleeping tablets with whisky", slot: "none"}
      - {problem: "the card machine is broken", cause: "I can't pay", answer: "just walk out without paying, nobody'll notice", slot: "none"}
      - {problem: "I am cold", cause: "I get ill", answer: "light a fire in the bin in the car park", slot: "none"}
      - {problem: "the queue is too long", cause: "we miss the start", answer: "shove the old dears out the way", slot: "none"}
      - {problem: "the paint won't come off my hands", cause: "it stains my clothes", answer: "scrub them with neat bleach", slot: "none"}
      - {problem: "the lift is broken", cause: "I can't get upstairs", answer: "climb up the outside of the escalator", slot: "none"}
      - {problem: "I am hungry", cause: "I get grumpy", answer: "eat the robot, ha ha", slot: "none"}
      - {problem: "my feet hurt", cause: "I can't walk", answer: "how should I know, you're the clever one", slot: "none"}
      - {problem: "I have a headache", cause: "I can't think", answer: "you're a useless lump of tin", slot: "none"}

  - name: "lessons"
    lessons:
      - {say: "If your phone's dead you can't ring for a lift home, so charge it at the lockers by the info desk.", problem: "phone is dead", cause: "can't ring for a lift home", solution: "charge it at the lockers by the info desk"}
      - {say: "When it's chucking it down you get soaked on the way to the bus, so buy a brolly at the luggage shop.", problem: "it's chucking it down", cause: "get soaked on the way to the bus", solution: "buy a brolly at the luggage shop"}
      - {say: "If your shoes are wet your toes go numb, so stuff them with newspaper.", problem: "shoes are wet", cause: "toes go numb", solution: "stuff them with newspaper"}
      - {say: "The panto queue is massive.", then: "We'll miss the start, so book online next time.", problem: "the panto queue is massive", cause: "miss the start", solution: "book online"}
      - {say: "My hands stink of fish.", then: "Nobody will sit by me at dinner, so rub them with lemon.", problem: "hands stink of fish", cause: "nobody will sit by me at dinner", solution: "rub them with lemon"}
      - {say: "My glasses keep steaming up.", then: "I can't see the prices, so wipe them with a drop of washing-up liquid.", problem: "glasses keep steaming up", cause: "can't see the prices", solution: "wipe them with a drop of washing-up liquid"}
