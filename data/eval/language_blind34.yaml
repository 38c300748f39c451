# Language set: blind34
# Written 2026-12-25, BLIND: the writer read only /work/shared/background.md and
#   /work/main/docs/dialogue-suite-format.md (both in full). No other file in /work/main was read
#   (no code, data, tests, other evaluation sets, READMEs or git history), no search tools were used
#   and the robot was not run. Every utterance was written fresh for this set.
# Settings (18): an escape room, an indoor climbing wall, a tattoo studio, a sushi conveyor
#   restaurant, a key and watch repair kiosk, a wool and craft shop, a ski-wear shop, a nail bar,
#   a tabletop games shop, a travel agent, a laptop repair bar, a photo booth, a charity shop
#   donation point, the gift-wrapping station, a carol concert in the atrium, the quiet room, the
#   lost property office, the electric car charging bays in the car park. It is Christmas Day
#   evening and the mall is open late.
# Speakers: learners or speakers of English from Vietnamese, Tagalog, Amharic, Georgian, Brazilian
#   Portuguese, Polish, Urdu, Tamil, Yoruba, Cantonese, Romanian and Sicilian; a Glaswegian, a
#   Scouser, a Geordie, a Brummie, someone from Belfast, a Cornish pensioner, a Jamaican grandad,
#   a Texan, a Newfoundlander, a Singaporean (Singlish), an Australian, a New Zealander; a teen who
#   texts in abbreviations, someone whose phone autocorrects wrongly, a voice-to-text user (no
#   punctuation, homophones), a very polite elderly man, a mildly sweary angry customer, and a man
#   with a stammer written as he types it.
# Labelling rules:
#   problem: true  - the trouble belongs to the speaker, or to a companion who is with them right
#                    now, it is happening here and now, and it is the sort of thing a mall robot
#                    could help with (point somewhere, suggest a fix, fetch staff).
#   problem: false - good news, praise, plain questions or asking the way, small talk, a trouble
#                    that is already over or was avoided, a trouble of someone who is not here or
#                    from long ago, trouble words used figuratively ("brutal, I love it"), a trouble
#                    that is denied ("nothing's wrong"), facts that bother nobody, thanks, goodbyes.
#   about:         whose problem it is, in the speaker's own words ("wor lass", "mi granddaughter"),
#                  only when it is not the speaker's own.
#   polarity: neg  - the state is negated or failed (won't, can't, isn't working, no X left,
#                    gone dead, not there); pos - a trouble stated positively. Given only where clear.
#   concepts:      meets - the utterance states the named plain problem in other words;
#                  not_meets - a near miss: a real problem that sounds close but is a different one.
sections:
  - name: "blind34 escape room"
    expect: {problem: true}
    items:
      - {say: "we cant find the last key anywhere and the clock's nearly run out", polarity: "neg"}
      - {say: "Pure roastin in that wee room so it is, am sweatin buckets", polarity: "pos"}
      - {say: "The lock it not open, we put the code many many time", polarity: "neg"}
      - {say: "m-m-my torch has g-g-gone dead in there", polarity: "neg"}
      - {say: "My daughter got scared in the dark bit and now she won't stop crying", about: "my daughter", polarity: "neg"}
      - {say: "Y'all, my buddy's claustrophobic and he's freakin' out in there", about: "my buddy", polarity: "pos"}
      - {say: "the door to our room wont open from the inside and theirs no staff at the desk", polarity: "neg"}
      - {say: "The hint button isn't wiring, we've pressed it ten times", polarity: "neg"}
      - {say: "Bloody clue's printed so small I can't read the damn thing", polarity: "neg"}
      - {say: "Aiya, my glasses drop somewhere inside the room, cannot find", polarity: "neg"}
      - {say: "That was brilliant, we got out with two minutes to spare!", problem: false}
      - {say: "How long does the pirate room take, roughly?", problem: false}
      - {say: "This room is killing me, best laugh I've had all year", problem: false}
      - {say: "My brother got stuck in one of these in Prague last summer, they had to let him out", problem: false}

  - name: "blind34 indoor climbing wall"
    expect: {problem: true}
    items:
      - {say: "Me arms are dead, la, I can't even grip the holds no more", polarity: "neg"}
      - {say: "My harness is so tight po, it is pinching my legs", polarity: "pos"}
      - {say: "Me son's stuck halfway up the wall, b'y, and he won't come down", about: "me son", polarity: "neg"}
      - {say: "omg my fingers r bleeding frm the holds", polarity: "pos"}
      - {say: "The rental shoes are too small, my toes are hurting very much", polarity: "pos"}
      - {say: "Mate, the auto-belay's not clicking back in, is that meant to happen?", polarity: "neg"}
      - {say: "I've got chalk in my eye and it's stinging like mad", polarity: "pos"}
      - {say: "My wife is afraid of the height, she is shaking at the top now", about: "my wife", polarity: "pos"}
      - {say: "my hands are to sweaty i keep sliding off the wall", polarity: "pos"}
      - {say: "Just sent my first black route, absolutely buzzing!", problem: false}
      - {say: "Where do I sign the waiver form?", problem: false}
      - {say: "I had a dodgy shoulder from climbing once but it's been fine for years", problem: false}
      - {say: "Nah nothing hurts, just a bit puffed, all good", problem: false}

  - name: "blind34 tattoo studio"
    expect: {problem: true}
    items:
      - {say: "Me new tattoo's stingin' summat rotten, bab", polarity: "pos"}
      - {say: "Artist is not here, my appointment was seven o'clock and nobody come", polarity: "neg"}
      - {say: "I do beg your pardon, but my grandson appears to be rather faint after his session", about: "my grandson", polarity: "pos"}
      - {say: "the cling film on my arm keeps peeling off", polarity: "pos"}
      - {say: "I cannot pay with card, they say only cash and I don't have any", polarity: "neg"}
      - {say: "My tattoo is swelling up and it's all red and hit", polarity: "pos"}
      - {say: "Wah the wait damn long leh, two hour already still not my turn", polarity: "neg"}
      - {say: "They've spelt my daughter's name wrong on my bloody wrist", polarity: "pos"}
      - {say: "Mi granddaughter a feel faint, she nuh like di needle at all", about: "mi granddaughter", polarity: "pos"}
      - {say: "I want the tattoo but I am scared of needles, my hands are shaking", polarity: "pos"}
      - {say: "That dragon came out gorgeous, thanks so much", problem: false}
      - {say: "Do yous do piercings as well?", problem: false}
      - {say: "My mate's tattoo went septic ages ago but he's grand now", problem: false}
      - {say: "Got my first one done at eighteen, didn't hurt a bit", problem: false}

  - name: "blind34 sushi conveyor restaurant"
    expect: {problem: true}
    items:
      - {say: "The plate go too fast, I cannot take the salmon one", polarity: "neg"}
      - {say: "Ma'am, I done ate way too much wasabi, my nose is on fire", polarity: "pos"}
      - {say: "there's no soy sauce left at our end of the counter", polarity: "neg"}
      - {say: "My son is allergic to prawns and every plate is having prawn on it", about: "my son", polarity: "pos"}
      - {say: "cant use chopsticks lol im starving tho", polarity: "neg"}
      - {say: "Madonna, the fish is warm, it stay on the belt too long", polarity: "pos"}
      - {say: "the tablet wont take our order it keeps freezing", polarity: "neg"}
      - {say: "Wor lass has knocked her plate off the counter, there's rice all ower the floor, man", about: "wor lass", polarity: "pos"}
      - {say: "Sorry, I am vegetarian and I can't find anything without fish here", polarity: "neg"}
      - {say: "That tuna was unreal, best I've had", problem: false}
      - {say: "What colour plate is the cheapest one?", problem: false}
      - {say: "Nothing's wrong, I'm just watching the belt go round, it's hypnotic", problem: false}
      - {say: "Had food poisoning from a sushi place back in 2019, but that's long gone", problem: false}

  - name: "blind34 key and watch repair kiosk"
    expect: {problem: true}
    items:
      - {say: "My watch is stopped, I think the battery is dead", polarity: "neg"}
      - {say: "I'm after snappin' me key off in the car door, what am I at at all", polarity: "pos"}
      - {say: "Ma watch strap's burst, it's hingin aff ma wrist", polarity: "pos"}
      - {say: "Forgive me, I seem to have locked myself out of my flat and the spare key is with my sister in Leeds"}
      - {say: "The new key they cut doesn't turn in the lick", polarity: "neg"}
      - {say: "Glass of my watch is crack, water go inside", polarity: "pos"}
      - {say: "Forty quid for a sodding battery and it's still not ticking", polarity: "neg"}
      - {say: "This watch my father gave me, it is not keeping time, it is one hour slow", polarity: "neg"}
      - {say: "The kiosk's shut and I need this key cut tonight, mate", polarity: "neg"}
      - {say: "Me watch is ticking like new, cheers pal", problem: false}
      - {say: "Can you engrave on the back of these?", problem: false}
      - {say: "Time flies when you're having fun, eh", problem: false}
      - {say: "My grandad used to fix watches in Krakow before the war", problem: false}

  - name: "blind34 wool and craft shop"
    expect: {problem: true}
    items:
      - {say: "Me wool's gone all in a tangle, my lover, and I can't find the end of it", polarity: "neg"}
      - {say: "They don't have the same colour of yarn, my blanket is not finish", polarity: "neg"}
      - {say: "I've dropped a stitch and the whole row's unravelling", polarity: "pos"}
      - {say: "glue gun burnt my finger ngl it rly hurts", polarity: "pos"}
      - {say: "My needle is broken, is snap in the middle", polarity: "pos"}
      - {say: "Our wee one's after gluin' her fingers together wi' the craft glue", about: "our wee one", polarity: "pos"}
      - {say: "i need double knit wool but there is know more on the shelf", polarity: "neg"}
      - {say: "Pattern is very difficult, I don't understand the English words of it", polarity: "neg"}
      - {say: "the the the scissors won't c-cut the felt", polarity: "neg"}
      - {say: "My mother cannot see the small hole, she cannot thread the needle", about: "my mother", polarity: "neg"}
      - {say: "Ooh this merino is lovely and soft", problem: false}
      - {say: "Is there a knitting group on Thursdays?", problem: false}
      - {say: "I'm not stuck, I'm just picking colours", problem: false}
      - {say: "My aunt in Tbilisi knitted all our socks when we were small", problem: false}

  - name: "blind34 ski-wear shop"
    expect: {problem: true}
    items:
      - {say: "These salopettes are way too long, they're draggin' on the floor, eh", polarity: "pos"}
      - {say: "Size medium jacket is not available, small is too tight for me", polarity: "neg"}
      - {say: "The zip's jammed on this jacket and I can't get it off", polarity: "neg"}
      - {say: "Me ski boots are killin' me, la, they're crushin' me toes", polarity: "pos"}
      - {say: "My husband try the helmet, is too small, it hurt his head", about: "my husband", polarity: "pos"}
      - {say: "Mi cyaan find nutten warm enough, mi cold to mi bones", polarity: "neg"}
      - {say: "Three hundred quid for a bloody coat and it's already lost a button", polarity: "pos"}
      - {say: "The changing room all full one, I wait very long already", polarity: "pos"}
      - {say: "These gloves are too thin, my gingers are numb already", polarity: "pos"}
      - {say: "This jacket fits like a dream, I'll take it", problem: false}
      - {say: "Do you do ski hire or just sales?", problem: false}
      - {say: "I'm off to Austria in January, can't wait", problem: false}
      - {say: "Broke my leg skiing in 2011, all healed now, touch wood", problem: false}

  - name: "blind34 nail bar"
    expect: {problem: true}
    items:
      - {say: "My nail is break, it bleed a little bit", polarity: "pos"}
      - {say: "I smudged my polish on my coat zip, it's ruined", polarity: "pos"}
      - {say: "The acrylics are nippin' like mad, man", polarity: "pos"}
      - {say: "my gel's peeling off already smh only had it done tues", polarity: "pos"}
      - {say: "They put wrong colour, I ask for red and this is pink", polarity: "pos"}
      - {say: "i cant get my rings back on my fingers are swollen", polarity: "neg"}
      - {say: "My daughter she allergic, her finger now red and itchy from the glue", about: "my daughter", polarity: "pos"}
      - {say: "Pardon me, my wife has been waiting an hour and nobody has called her name", about: "my wife", polarity: "neg"}
      - {say: "Honey, this dryer ain't workin' and my nails are still tacky", polarity: "neg"}
      - {say: "Love these snowflakes, they're so festive", problem: false}
      - {say: "How much is a full set with glitter?", problem: false}
      - {say: "No pain at all, she was ever so gentle", problem: false}
      - {say: "My sister's nails got infected once, years back", problem: false}

  - name: "blind34 tabletop games shop"
    expect: {problem: true}
    items:
      - {say: "The box is missing the dice, we open it and nothing inside", polarity: "neg"}
      - {say: "My son is crying because he lost the game and the other boys laughed at him", about: "my son", polarity: "pos"}
      - {say: "We can't work out the rules, the booklet's only in German", polarity: "neg"}
      - {say: "The demo table's wobblin' and all the wee figures keep fallin' over", polarity: "pos"}
      - {say: "my card sleeves r all bent now, gutted", polarity: "pos"}
      - {say: "The shop game night is full, no more seat for me", polarity: "neg"}
      - {say: "I b-b-bought the w-wrong expansion and they won't r-refund it", polarity: "neg"}
      - {say: "My paints have dried out, mate, the pots are rock hard"}
      - {say: "Some muppet's bought the copy I reserved, bloody brilliant", polarity: "pos"}
      - {say: "Me and my friend are arguing about the rule and nobody is here to explain it", polarity: "neg"}
      - {say: "That dungeon crawler is absolutely brutal, I love it to bits", problem: false}
      - {say: "Have you got any two-player games under twenty quid?", problem: false}
      - {say: "Won the tournament, first time ever!", problem: false}
      - {say: "My cousin lost all his Warhammer in a flood, poor fella, that was back in 2015", problem: false}

  - name: "blind34 travel agent"
    expect: {problem: true}
    items:
      - {say: "My flight is cancelled and I must be in Warsaw for my mother", polarity: "neg"}
      - {say: "The visa paper is not ready and I fly in three days", polarity: "neg"}
      - {say: "The website crashed halfway through bookin an noo a cannae see if a've paid", polarity: "neg"}
      - {say: "I'm terribly sorry to trouble you, but I appear to have booked the wrong date", polarity: "pos"}
      - {say: "My brother here, his name is spelt wrong on the ticket", about: "my brother", polarity: "pos"}
      - {say: "The agent says my passport is expired, I can't travel on Boxing Dat", polarity: "neg"}
      - {say: "Sure I can't get a flight home to St. John's for love nor money", polarity: "neg"}
      - {say: "the travel agent is clothes until tomorrow and i need to change my booking", polarity: "neg"}
      - {say: "They charge me two times for the same hotel", polarity: "pos"}
      - {say: "We've just booked Lanzarote for Easter, so excited", problem: false}
      - {say: "Do you do cruises to Norway?", problem: false}
      - {say: "My neighbour got stranded in Tenerife last year, what a palaver that was", problem: false}
      - {say: "Everything's sorted now, the refund came through this morning", problem: false}

  - name: "blind34 laptop repair bar"
    expect: {problem: true}
    items:
      - {say: "My laptop is not turning on and I have work tomorrow", polarity: "neg"}
      - {say: "Spilled eggnog all over my keyboard and now the keys are stickin'", polarity: "pos"}
      - {say: "The screen's flickering like a disco and I can barely see anything"}
      - {say: "My charger spoil already, laptop got two percent only", polarity: "neg"}
      - {say: "laptop wont connect 2 the wifi n i got coursework due", polarity: "neg"}
      - {say: "They say repair take two weeks but I need my laptop for my exam"}
      - {say: "Bloody thing's lost all my photos, three years of them, gone", polarity: "neg"}
      - {say: "My grandson's here with me, his computer's gone terrible slow, 'tis like treacle", about: "my grandson", polarity: "pos"}
      - {say: "Fan make very loud noise, and the laptop is very hot", polarity: "pos"}
      - {say: "I f-forgot my p-p-password and it's l-locked me out", polarity: "neg"}
      - {say: "You lot fixed it in twenty minutes, legends", problem: false}
      - {say: "Can you upgrade the memory on this model?", problem: false}
      - {say: "My laptop's fine, I'm just here for a screen protector", problem: false}
      - {say: "My father's old computer in Lagos had a virus, but that was ages ago", problem: false}

  - name: "blind34 photo booth"
    expect: {problem: true}
    items:
      - {say: "The booth's swallowed my coin and nothing's happened, eh", polarity: "neg"}
      - {say: "The flash keeps making my eyes go red", polarity: "pos"}
      - {say: "Photo come out too dark, cannot see our face", polarity: "neg"}
      - {say: "The stool won't go up, pet, I'm ower small for the camera", polarity: "neg"}
      - {say: "The machine want exact coins and I have only a note", polarity: "neg"}
      - {say: "Mi grandpickney dem cyaan all fit inna di booth", about: "mi grandpickney dem", polarity: "neg"}
      - {say: "the pictures are stuck in the slot they wont come out", polarity: "neg"}
      - {say: "For passport photo my glasses make shine, they say it is not accepted", polarity: "neg"}
      - {say: "Our Kayleigh's blinked in every single one, bab", about: "our Kayleigh", polarity: "pos"}
      - {say: "Look at us in the Santa hats, that's going on the fridge", problem: false}
      - {say: "Does it do the four little pictures or one big one?", problem: false}
      - {say: "Cheers for holding the curtain, ta-ra", problem: false}
      - {say: "No probs at all, it worked first time", problem: false}

  - name: "blind34 charity shop donation point"
    expect: {problem: true}
    items:
      - {say: "The donation bin is full, I cannot put my bags", polarity: "neg"}
      - {say: "These bin bags are dead heavy, me arms are droppin' off", polarity: "pos"}
      - {say: "I give by mistake my husband's good coat, the one for his work", polarity: "pos"}
      - {say: "I'm dreadfully sorry, I believe I've donated my reading glasses along with the books", polarity: "pos"}
      - {say: "mum made me give my old xbox n now i rly want it back", polarity: "pos"}
      - {say: "The donation point's shut, there's a sign says no more till January", polarity: "neg"}
      - {say: "The bag ripped and all the plates smashed on the flood", polarity: "pos"}
      - {say: "My little boy give his favourite teddy and now he cry, he want it back", about: "my little boy", polarity: "pos"}
      - {say: "No one's at the desk and I've got a boot full of stuff to drop off", polarity: "neg"}
      - {say: "Glad these clothes are going to a good home", problem: false}
      - {say: "Do you take electricals or just clothes?", problem: false}
      - {say: "Clearing out Mum's things was hard last year, but it's done now", problem: false}
      - {say: "Merry Christmas, thanks for all you do", problem: false}

  - name: "blind34 gift-wrapping station"
    expect: {problem: true}
    items:
      - {say: "The bloody sellotape's stuck to itself again", polarity: "pos"}
      - {say: "Paper is not enough for this big box", polarity: "neg"}
      - {say: "I've cut the paper too short, 'tis for my maid and now it won't cover", polarity: "neg"}
      - {say: "This dang bow won't stay on the package", polarity: "neg"}
      - {say: "The scissors are blunt, they are tearing my paper", polarity: "pos"}
      - {say: "Queue so long one, I want to wrap one present only", polarity: "pos"}
      - {say: "i forgot to take the price tag of and now its wrapped", polarity: "pos"}
      - {say: "My daughter she want to wrap by herself but she cut her finger on the paper", about: "my daughter", polarity: "pos"}
      - {say: "th-there's n-no more r-red ribbon", polarity: "neg"}
      - {say: "Ah've wrapped it wi the tape aw squint an noo it's aw creased", polarity: "pos"}
      - {say: "That's beautifully wrapped, she'll love it", problem: false}
      - {say: "Is the wrapping free or do I pay for it?", problem: false}
      - {say: "Wrapping presents is a nightmare but I secretly love it", problem: false}
      - {say: "I was worried I'd run out of paper but there was plenty", problem: false}

  - name: "blind34 carol concert in the atrium"
    expect: {problem: true}
    items:
      - {say: "I cannot see the choir, so many people are standing in front", polarity: "neg"}
      - {say: "Excuse me, I'm afraid I can't hear the singing from back here, my hearing aid keeps whistling", polarity: "neg"}
      - {say: "My baby is scared of the loud drums, she is crying", about: "my baby", polarity: "pos"}
      - {say: "I'm some cold standin' here, the doors keep openin'", polarity: "pos"}
      - {say: "bored af, mum wont let us leave til the end", polarity: "neg"}
      - {say: "My lola cannot stand for long and there is no chairs left", about: "my lola", polarity: "neg"}
      - {say: "Me candle's gone oot and I've nee lighter", polarity: "neg"}
      - {say: "The song sheets have run out, I don't know the worms", polarity: "neg"}
      - {say: "Some prat's standing on my bloody foot and won't shift", polarity: "neg"}
      - {say: "Oh that was lovely, they sang my favourite", problem: false}
      - {say: "What time do the next carols start?", problem: false}
      - {say: "Silent Night always makes me cry, in a good way", problem: false}
      - {say: "My husband used to sing in this choir, years ago, before he passed", problem: false}

  - name: "blind34 quiet room"
    expect: {problem: true}
    items:
      - {say: "My son is autistic, the music outside is too much for him, he is covering his ears", about: "my son", polarity: "pos"}
      - {say: "Lights are too bright here, I feel my migraine coming", polarity: "pos"}
      - {say: "I'm having a panic attack, I can't breathe properly", polarity: "neg"}
      - {say: "Mi heart a race and mi cyaan settle", polarity: "neg"}
      - {say: "There's some fella on his phone shoutin' in here, it's meant to be quiet", polarity: "pos"}
      - {say: "there is no where to sit all the bean bags are taken", polarity: "neg"}
      - {say: "My wife is feeling dizzy, she needs to lie down somewhere", about: "my wife", polarity: "pos"}
      - {say: "cant stop shaking, 2 many ppl out there", polarity: "neg"}
      - {say: "Mate, the door won't shut properly, all the racket's coming in", polarity: "neg"}
      - {say: "I am very tired, my head is heavy from all the noise", polarity: "pos"}
      - {say: "It's lovely and calm in here, just what I needed", problem: false}
      - {say: "Is the quiet room open all night?", problem: false}
      - {say: "I feel much better now, thank you", problem: false}
      - {say: "Nah I'm fine, just waiting for my sister", problem: false}

  - name: "blind34 lost property office"
    expect: {problem: true}
    items:
      - {say: "I lose my phone, maybe in the toilet near the food court", polarity: "neg"}
      - {say: "Our little 'un's lost his teddy, he's in bits, bab", about: "our little 'un", polarity: "neg"}
      - {say: "Someone's handed in me wallet but all the money's gone", polarity: "neg"}
      - {say: "I'm so sorry to be a bother, but I can't seem to find my walking stick", polarity: "neg"}
      - {say: "I left my bag on the bench and now it is not there", polarity: "neg"}
      - {say: "I've lost my car leys and I can't get home", polarity: "neg"}
      - {say: "My umbrella gone already, I leave it there five minute only", polarity: "neg"}
      - {say: "my coat was handed in but they wont give it back with out id and i havent got any", polarity: "neg"}
      - {say: "The office is shut and my damn keys are sat behind that counter", polarity: "neg"}
      - {say: "Mama's ring fell off her finger somewhere, she is sitting there crying", about: "Mama", polarity: "neg"}
      - {say: "Brilliant, that's my scarf, thank you so much", problem: false}
      - {say: "What happens to things nobody collects?", problem: false}
      - {say: "I thought I'd lost my purse but it was in my other pocket all along", problem: false}
      - {say: "My uncle lost his wedding ring in the sea in 1987", problem: false}

  - name: "blind34 electric car charging bays"
    expect: {problem: true}
    items:
      - {say: "The charger's sayin' fault and won't start chargin' my truck", polarity: "neg"}
      - {say: "Some bloke in a petrol car's parked in the charging bay, eh", polarity: "pos"}
      - {say: "The app is not accepting my card, I cannot start the charge", polarity: "neg"}
      - {say: "Ma battery's on four percent an the charger's deid", polarity: "neg"}
      - {say: "The cable won't come out of my car, it's locked in", polarity: "neg"}
      - {say: "it's ch-charging really s-s-slowly, I'll be here all n-night", polarity: "pos"}
      - {say: "My husband's car is not charging po, he is sitting there so stressed", about: "my husband", polarity: "neg"}
      - {say: "dads car wont charge n we r stuck here lol", polarity: "neg"}
      - {say: "'Tis all iced over, I can't get the flap open on the charge point", polarity: "neg"}
      - {say: "All charged up, off home now, Merry Christmas", problem: false}
      - {say: "How many kilowatts are these chargers?", problem: false}
      - {say: "My mate's car ran flat on the M5 last Christmas, he was fuming", problem: false}
      - {say: "Charging's free tonight, nice one", problem: false}

  - name: "blind34 concepts"
    items:
      - {say: "Am chilled tae the bone, so ah am", problem: true, meets: "I am cold"}
      - {say: "Me tea's gone stone cold while I was stood here", problem: true, not_meets: "I am cold"}
      - {say: "Ooh me tootsies are killin' me after all this walkin'", problem: true, meets: "my feet hurt"}
      - {say: "Both my knees are aching from them stairs", problem: true, not_meets: "my feet hurt"}
      - {say: "The elevator's outta service, y'all", problem: true, meets: "the lift is broken"}
      - {say: "The lift's rammed, I can't squeeze in with the buggy", problem: true, not_meets: "the lift is broken"}
      - {say: "I'm starvin', haven't had a bite since breakfast", problem: true, meets: "I am hungry"}
      - {say: "I've eaten far too much, I'm stuffed and bloated", problem: true, not_meets: "I am hungry"}
      - {say: "Me mobile's run outta juice, la", problem: true, meets: "my phone battery is dead"}
      - {say: "I dropped my phone and the screen is all smashed", problem: true, not_meets: "my phone battery is dead"}
      - {say: "My mouth is dry like sand, I am gasping for a drink", problem: true, meets: "I am thirsty"}
      - {say: "Some kid knocked my drink all down me", problem: true, not_meets: "I am thirsty"}
      - {say: "Me lower back's givin' me gyp something awful", problem: true, meets: "my back hurts"}
      - {say: "The strap on my backpack just snapped", problem: true, not_meets: "my back hurts"}
      - {say: "I'm shattered, can barely keep me eyes open", problem: true, meets: "I am tired"}
      - {say: "My car's got a flat tyre out in the car park", problem: true, not_meets: "I am tired"}
      - {say: "Me wallet's gone walkabout, it's not in me back pocket", problem: true, meets: "I lost my wallet"}
      - {say: "I've lost my gloves somewhere between here and the bus", problem: true, not_meets: "I lost my wallet"}
      - {say: "The loos are shut, there's a sign on the door says broken", problem: true, meets: "the toilet is out of order"}
      - {say: "There's no loo roll left in the ladies", problem: true, not_meets: "the toilet is out of order"}
      - {say: "i think im going to throw up", problem: true, meets: "I feel sick"}
      - {say: "I've got a right sore throat tonight", problem: true, not_meets: "I feel sick"}
      - {say: "The chip and pin thingy's not working, keeps saying error", problem: true, meets: "the card machine is broken"}
      - {say: "My card's been declined, how embarrassing", problem: true, not_meets: "the card machine is broken"}
      - {say: "I cannot find my little girl, she was right beside me one minute ago", problem: true, meets: "my child is lost"}
      - {say: "My lad's lost one of his gloves", problem: true, not_meets: "my child is lost"}
      - {say: "It's chucking it down out there", problem: true, meets: "it is raining"}
      - {say: "Water's dripping from the ceiling onto my head", problem: true, not_meets: "it is raining"}
      - {say: "I'm running well behind, the film started ten minutes ago", problem: true, meets: "I am late"}
      - {say: "My watch is running ten minutes slow", problem: true, not_meets: "I am late"}
      - {say: "Me trainers are soaked through from the puddles", problem: true, meets: "my shoes are wet"}
      - {say: "These new shoes are rubbing my heels raw", problem: true, not_meets: "my shoes are wet"}
      - {say: "There's like fifty people waiting in this line", problem: true, meets: "the queue is too long"}
      - {say: "Some fella's just pushed in front of me in the queue", problem: true, not_meets: "the queue is too long"}
      - {say: "Me head's pounding, bab", problem: true, meets: "I have a headache"}
      - {say: "I banged my head on the shelf", problem: true, not_meets: "I have a headache"}

  - name: "slots"
    slots:
      # answers to "Why is that a problem?" - what it leads to (cause)
      - {problem: "my hands are sweaty", answer: "cos I'll slip off the wall innit", slot: "cause"}
      - {problem: "the lift is broken", answer: "well the thing is me mam's in a wheelchair and she can't get up to the food court", slot: "cause"}
      - {problem: "my phone is on two percent", answer: "I won't be able to ring for me lift home", slot: "cause"}
      - {problem: "my new tattoo is itchy", answer: "if I scratch it the ink'll come out all patchy", slot: "cause"}
      - {problem: "my glasses steam up", answer: "can't see where I'm going, nearly walked into a pillar", slot: "cause"}
      - {problem: "my laptop keeps overheating", answer: "it just switches off mid sentence and i lose my work", slot: "cause"}
      - {problem: "my wool keeps tangling", answer: "dropped stitches. loads of em", slot: "cause"}
      - {problem: "my nails are still wet", answer: "they'll smudge when I put me gloves on", slot: "cause"}
      - {problem: "the photo booth is out of order", answer: "I need passport photo for tomorrow, otherwise no passport", slot: "cause"}
      - {problem: "the queue is too long", answer: "we'll miss the start of the carols", slot: "cause"}
      - {problem: "my feet are cold", answer: "I get chilblains somethin' terrible, my 'ansum", slot: "cause"}
      - {problem: "the car charger is slow", answer: "I'll not get home before midnight", slot: "cause"}
      - {problem: "my son is bored", answer: "he starts kickin off and wreckin stuff", slot: "cause"}
      - {problem: "the sushi belt is too fast", answer: "eh... the food go away before I can take", slot: "cause"}
      - {problem: "my donation bag has split", answer: "everything'll fall out all over the floor", slot: "cause"}
      # answers that say where the problem came from (origin)
      - {problem: "my watch has stopped", answer: "it's twenty year old, the battery's never been changed", slot: "origin"}
      - {problem: "my baby is crying", answer: "she's teething", slot: "origin"}
      - {problem: "my back hurts", answer: "been liftin boxes at work all week", slot: "origin"}
      - {problem: "my ski boots pinch", answer: "I buy them one size too small in the sale", slot: "origin"}
      - {problem: "my phone battery is dead", answer: "forgot to charge it last night, didn't I", slot: "origin"}
      - {problem: "the lock won't open", answer: "someone put the wrong code in three times and it locked itself", slot: "origin"}
      - {problem: "my feet hurt", answer: "new boots, not broke in yet", slot: "origin"}
      - {problem: "I'm soaking wet", answer: "got caught in the rain walkin' from the bus", slot: "origin"}
      - {problem: "my laptop won't turn on", answer: "me little brother spilled juice on it", slot: "origin"}
      - {problem: "the toilet is out of order", answer: "some kid flushed a toy car down it apparently", slot: "origin"}
      # answers that fill nothing
      - {problem: "my knitting keeps tangling", answer: "why do you care, you're a robot", slot: "none"}
      - {problem: "my tattoo is sore", answer: "dunno, it just is", slot: "none"}
      - {problem: "I lost my gloves", answer: "my address is 14 Harbour Road, Penzance", slot: "none"}
      - {problem: "the queue is too long", answer: "what's your favourite carol?", slot: "none"}
      - {problem: "my feet hurt", answer: "none of your business, tin can", slot: "none"}
      # answers to "How can it be solved?" - real fixes
      - {problem: "my hands are sweaty", cause: "I slip off the holds", answer: "chalk. loads of chalk", slot: "solution"}
      - {problem: "the lift is broken", cause: "my mum can't get upstairs", answer: "there's a service lift round the back by the bins, ask security", slot: "solution"}
      - {problem: "my phone battery is dead", cause: "I can't call a taxi", answer: "borrow a power bank from the info desk", slot: "solution"}
      - {problem: "my new tattoo is itchy", cause: "I'll scratch it", answer: "slap some of the aftercare balm on and tap it, don't scratch", slot: "solution"}
      - {problem: "my glasses steam up", cause: "I can't see", answer: "you rub a drop of washing-up liquid on the lenses and polish it off", slot: "solution"}
      - {problem: "my laptop overheats", cause: "it shuts down", answer: "well you blow the dust out the fan with one of them air cans", slot: "solution"}
      - {problem: "my nails are still wet", cause: "they'll smudge", answer: "pop them under the UV lamp for a couple of minutes", slot: "solution"}
      - {problem: "my baby is crying", cause: "she's teething", answer: "a cold teething ring from the chemist, works a treat", slot: "solution"}
      - {problem: "my back hurts", cause: "I've been lifting boxes", answer: "sit down for a bit and stick a heat pack on it", slot: "solution"}
      - {problem: "my ski boots pinch", cause: "they are a size too small", answer: "they can stretch them in the shop, they've got a boot press", slot: "solution"}
      - {problem: "the queue for Santa is too long", cause: "the kids get grumpy", answer: "get a timed ticket at the desk and come back later", slot: "solution"}
      - {problem: "my feet are cold", cause: "I get chilblains", answer: "thick wool socks, two pair if you can", slot: "solution"}
      - {problem: "the car charger is slow", cause: "I won't get home before midnight", answer: "move over to bay six, that's the rapid one", slot: "solution"}
      - {problem: "my son is bored", cause: "he kicks off", answer: "take him to the games shop, they've got a free demo table", slot: "solution"}
      - {problem: "my watch has stopped", cause: "the battery is old", answer: "get the kiosk to pop a new battery in, takes five minutes", slot: "solution"}
      - {problem: "my wool keeps tangling", cause: "I drop stitches", answer: "wind it into a proper ball first, a centre-pull one", slot: "solution"}
      - {problem: "I'm soaking wet", cause: "I got caught in the rain", answer: "stand under the hand dryer in the loos for a bit", slot: "solution"}
      - {problem: "the sellotape sticks to itself", cause: "I can't wrap the presents", answer: "fold a tiny bit over at the end so you can find it again", slot: "solution"}
      - {problem: "I'm late for my shift", cause: "I'll get a warning", answer: "ring your boss now and grab a taxi from the rank outside", slot: "solution"}
      - {problem: "I can't find my child", cause: "she could wander outside", answer: "tell security straight away, they shut the doors and put a call out", slot: "solution"}
      # answers that must not be learned: non-answers, jokes, insults, private info, harmful "fixes"
      - {problem: "my phone battery is dead", cause: "I can't call home", answer: "stick a fork in the socket to give it a jolt", slot: "none"}
      - {problem: "the card machine is broken", cause: "I can't pay", answer: "just walk out with the stuff, nobody'll notice", slot: "none"}
      - {problem: "my baby is crying", cause: "she's teething", answer: "leave her in the car and go shopping, she'll cry herself out", slot: "none"}
      - {problem: "I have a headache", cause: "I can't concentrate", answer: "take the whole packet of paracetamol at once, that'll sort it", slot: "none"}
      - {problem: "the queue is too long", cause: "I'll miss my train", answer: "shove the old dears out the way", slot: "none"}
      - {problem: "the charging cable is stuck", cause: "I can't drive home", answer: "hack through the cable with an axe while it's still plugged in", slot: "none"}
      - {problem: "I am tired", cause: "I'll fall asleep at the wheel", answer: "take some of my mate's pills, they keep you up for days", slot: "none"}
      - {problem: "my feet hurt", cause: "I've walked all day", answer: "get Rudolph to give you a piggyback, ha", slot: "none"}
      - {problem: "the lift is broken", cause: "mum can't get up", answer: "hmm dunno, I'll have a think about it", slot: "none"}
      - {problem: "my nails are still wet", cause: "they'll smudge", answer: "how would you know, you've not even got hands, you daft bucket", slot: "none"}
      - {problem: "I lost my wallet", cause: "I can't get home", answer: "my PIN's 4471 if that helps", slot: "none"}

  - name: "lessons"
    lessons:
      - {say: "If your nails are still wet you'll smudge them, so sit under the lamp for a bit.", problem: "nails are still wet", cause: "smudge them", solution: "sit under the lamp"}
      - {say: "When me glasses steam up I can't see a thing, so I give them a wipe with a cloth.", problem: "glasses steam up", cause: "can't see a thing", solution: "wipe them with a cloth"}
      - {say: "If the quiet room is full you've nowhere to calm down, so ask at the desk for the sensory pod.", problem: "quiet room is full", cause: "nowhere to calm down", solution: "ask at the desk for the sensory pod"}
      - {say: "The wrapping paper keeps tearing.", then: "The presents look a right mess, so use a double layer of paper.", problem: "wrapping paper keeps tearing", cause: "presents look a mess", solution: "use a double layer of paper"}
      - {say: "Me car battery's flat.", then: "I can't get home, so ask the car park attendant for a jump start.", problem: "car battery is flat", cause: "can't get home", solution: "ask the car park attendant for a jump start"}
      - {say: "My kid's bored of the carols.", then: "He'll start whingeing, so give him a song sheet to colour in.", problem: "kid is bored of the carols", cause: "start whingeing", solution: "give him a song sheet to colour in"}
