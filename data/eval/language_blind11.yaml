# blind11 language set - written 2026-12-24, BLIND.
# The author read ONLY /work/shared/background.md and /work/main/docs/dialogue-suite-format.md;
# nothing else under /work/main (no code, data, other sets, tests or lexicons) was opened, listed
# or searched, and the project was not run. The file was checked by nothing but a YAML parse.
#
# Settings (chosen to be new): a department store's bed and furniture floor, a bookshop, an
# electronics store with its wall of demo TVs, a music and instrument shop, a craft and fabric shop,
# a sensory-friendly "quiet hour", the mall on a heatwave day with broken air conditioning, a New
# Year's Eve fireworks crowd, a fashion show on the atrium stage, a job fair, a blood donation van in
# the car park, a vaccination clinic, a charity bucket collection, a photo booth, a key-cutting and
# locksmith kiosk.
# Speakers: a teenager on a first job, a nervous first-time visitor, a parent of a child with
# autism, an older couple, a tourist with little English, a person with a stammer (written out),
# a night-shift worker, a woman pregnant with twins, a man with a bad back, a person with a walking
# stick, London, Geordie, Indian-English and South African voices, texters (no apostrophes, "u",
# emoji), ramblers and hedgers.
#
# What counts as a problem (problem: true): the speaker's own trouble, or the trouble of a
# companion who is here with them (child, parent, partner, friend, dog), here and now, of a kind a
# mall robot could help with - whether or not a complaint word is used. Not a problem
# (problem: false): good news, compliments, plain questions and directions, small talk, trouble that
# is already over or was averted, trouble of someone absent or long ago, trouble words used
# figuratively ("killing it"), negated trouble ("I'm not tired"), facts that sound like trouble but
# are nobody's trouble, thanks and goodbyes.
# about: whom the problem is about when it is not the speaker, written as the speaker says it.
# polarity: neg = the problem is a negated or failed state ("won't", "can't", "isn't working",
# "no signal"); pos otherwise.
#
# Slot labels (what the answer is, given the problem and, if present, the cause):
#   cause    = a consequence that makes the problem a problem ("I'll miss my slot"), answer to
#              "Why is that a problem?"
#   origin   = where the problem came from ("I've just given blood"), also an answer to "why"
#   solution = what to do about it, answer to "How?" (a solution given to "why" must still be
#              recognised as a solution and never stored as a cause)
#   none     = refusal, question, joke, insult, private information, unrelated remark, "dunno"
# A slot test with `cause` given is the answer to "How?"; without it, the answer to "why".

sections:
  - name: blind11 bed and furniture floor
    expect: {problem: true}
    items:
      - "Excuse me, I've been bouncing on mattresses for an hour and now my back's gone again."
      - "Oh no, the wardrobe box won't go in the boot, it's a good foot too long."
      - "Right, I've lost my daughter somewhere between the wardrobes and the kitchen displays."
      - {say: "My mum's been stood here twenty minutes and her hip's giving her gyp.", about: "my mum"}
      - "I think I've left my car keys on one of the display beds and there's about forty of them."
      - "The tape measure I brought has snapped and I need to know if this headboard will fit."
      - "sorry theres nobody on the till up here and ive been waiting ages"
      - "Honestly, my legs are like jelly, I've walked this whole floor three times."
      - "I can't carry this lamp and the cushions and hold my toddler's hand all at once."
      - "The lift up to the furniture floor keeps going straight past us."
      - "I sat down on this corner sofa and now my back won't let me get up again."
      - {say: "We finally found a mattress we both like, after six shops!", problem: false}
      - {say: "Which floor are the beds on, please?", problem: false}
      - {say: "My brother bought this exact sofa years ago and the cushions went flat, but he lives in Australia now.", problem: false}
      - {say: "That recliner is to die for.", problem: false}

  - name: blind11 bookshop
    expect: {problem: true}
    items:
      - "I c-c-can't find the b-book my son needs for school, they've moved all the sh-shelves."
      - "Excuse me, the book I reserved isn't behind the counter and they say there's no record of it."
      - "I've just knocked my hot chocolate all over the book I've paid for."
      - "My reading glasses are at home and I can't read a single price sticker."
      - {say: "Sorry, my lad's having a meltdown in the kids' corner, it's all got too much for him.", about: "my lad"}
      - "The one I want is on the top shelf and I can't reach it with my stick in the other hand."
      - "my phones on 2% and my ticket for the author signing is on it"
      - "I've been round every shelf twice and I honestly can't find the way out of this place."
      - "I'm after a book for my grandson but I've forgotten the title and he's not answering his phone."
      - {say: "Have you read the new one by that Irish author? It's brilliant.", problem: false}
      - {say: "Where's the cookery section?", problem: false}
      - {say: "The villain in this thriller gets stabbed on page ten, brutal!", problem: false}
      - {say: "I was dying to read this and it's finally out.", problem: false}

  - name: blind11 electronics store and demo TVs
    expect: {problem: true}
    items:
      - "The racket off those demo TVs is giving me a splitting headache."
      - "Sorry, the laptop I bought this morning won't even switch on."
      - {say: "My son's got his fingers stuck in the back of the games console display.", about: "my son"}
      - "I've been stood at the help desk twenty minutes and nobody's come."
      - "These headphones pinch that much my ears are throbbing."
      - "the handle on the box for my new telly just snapped and its massive, i cant carry it"
      - "Excuse me, the card machine keeps saying declined but I know there's money in my account."
      - "I've bought the wrong charger, it doesn't fit my tablet at all."
      - "All the flashing on that wall of screens is making me feel dizzy."
      - "I've just looked at my banking app and they've charged me twice for the same headphones."
      - {say: "That 85-inch one looks unreal, the picture is so sharp.", problem: false}
      - {say: "Do you know if they price-match here?", problem: false}
      - {say: "The telly on the end is showing a disaster film with a flood, looks terrifying.", problem: false}
      - {say: "My old laptop died last year, so I'm just having a browse.", problem: false}
      - {say: "Nearly dropped the tablet but I caught it, phew.", problem: false}

  - name: blind11 music and instrument shop
    expect: {problem: true}
    items:
      - "I've been trying guitars for ages and now my fingertips are raw."
      - "Argh, I've snapped my top string and my lesson's in half an hour."
      - {say: "My daughter's violin case has lost its strap and she can't carry it.", about: "my daughter"}
      - {say: "The drum demo is that loud my little girl is crying with her hands over her ears.", about: "my little girl"}
      - "I don't know what size cello to get for my son and there's nobody here to ask."
      - "I've dropped my plectrum inside the guitar and I can't shake it out."
      - "We're playing on the atrium stage in an hour and I've left my guitar lead at home."
      - {say: "Listen to this riff, I finally nailed it!", problem: false}
      - {say: "Do you sell ukulele strings?", problem: false}
      - {say: "That drummer on the stage absolutely killed it.", problem: false}
      - {say: "My piano teacher broke her wrist years ago and still plays beautifully.", problem: false}

  - name: blind11 craft and fabric shop
    expect: {problem: true}
    items:
      - "The fabric I want is on a roll that's too heavy for me to lift down."
      - "Oh no, I've cut the ribbon two inches short."
      - "I've got glitter in my eye from the sample pot and it's stinging like mad."
      - "I've stabbed my thumb on a pin and it won't stop bleeding."
      - "They've sold out of the wool I need and I'm halfway through a jumper for my grandson."
      - "I'm carrying twins and I can't stand in this queue for the cutting counter any longer."
      - "Sorry to bother you, the lady measured wrong and I've only got one metre, I asked for two."
      - "The glue gun on the demo table has burnt my finger and it's blistering."
      - {say: "Look at this velvet, isn't it gorgeous?", problem: false}
      - {say: "How much is the tartan a metre?", problem: false}
      - {say: "My sewing machine was a nightmare last month but the man fixed it.", problem: false}
      - {say: "I nearly bought the wrong thread but I checked the number just in time.", problem: false}

  - name: blind11 quiet hour
    expect: {problem: true}
    items:
      - {say: "My son has autism and the music's come back on in the middle of the quiet hour, he's covering his ears.", about: "my son"}
      - {say: "The lights were supposed to be dimmed for quiet hour but they're on full blast and my boy is getting really distressed.", about: "my boy"}
      - "I've forgotten his ear defenders in the car and it's a long walk back."
      - {say: "My daughter won't walk past the balloon stall, she's frozen to the spot and screaming.", about: "my daughter"}
      - "We came for the quiet hour but we've got the time wrong and it's absolutely heaving."
      - {say: "Quiet hour is brilliant, he's actually enjoying shopping for once.", problem: false}
      - {say: "What time does the quiet hour start on Saturdays?", problem: false}
      - {say: "He had a wobble earlier but he's calm now, thanks.", problem: false}

  - name: blind11 heatwave with broken air con
    expect: {problem: true}
    items:
      - "It's boiling in here, is the air con even on?"
      - "I'm melting."
      - {say: "My dog's panting like mad, it's far too hot in here for him.", about: "my dog"}
      - {say: "My nan's gone all pale and dizzy, I think it's the heat.", about: "my nan"}
      - "honestly its like a sauna on the top floor 🥵"
      - "The ice cream cake I bought for the party is melting and I've got an hour's drive."
      - "I've got no water left and the kiosk has sold out."
      - {say: "The baby's all red and sweaty and won't settle in the pram.", about: "the baby"}
      - "My feet have swollen up in this heat and my sandals are cutting in."
      - "Sweat's pouring off me and I've got a job interview in twenty minutes."
      - {say: "Gorgeous day out there, isn't it?", problem: false}
      - {say: "The air con's back on, thank goodness, it's lovely in here now.", problem: false}
      - {say: "It was forty degrees in Seville when we went last summer.", problem: false}
      - {say: "They say it'll be another scorcher tomorrow.", problem: false}

  - name: blind11 New Year's Eve fireworks crowd
    expect: {problem: true}
    items:
      - "I can't see a thing over all these heads and the fireworks start in five minutes."
      - "Oh no, I've been split up from my friends in the crowd and my phone's got no signal."
      - {say: "My dad is getting squashed against the railing.", about: "my dad"}
      - {say: "The bangs are terrifying my dog, he's shaking all over.", about: "my dog"}
      - {say: "My little one needs a wee and the toilet queue is a mile long.", about: "my little one"}
      - "It's freezing out on the terrace and I've left my coat in the car."
      - "Someone's spilled prosecco all down my back."
      - "The last tram home goes at half twelve and I've no idea which exit is quickest."
      - {say: "My little lad's lost a glove and his hand is frozen.", about: "my little lad"}
      - {say: "Happy New Year, robot! 🎆", problem: false}
      - {say: "Those fireworks were amazing, best ones yet.", problem: false}
      - {say: "What time do the fireworks start?", problem: false}
      - {say: "That last rocket was the bomb!", problem: false}
      - {say: "A lad got hit by a stray rocket here a few years back, terrible it was.", problem: false}

  - name: blind11 fashion show on the atrium stage
    expect: {problem: true}
    items:
      - "I'm meant to be walking in the show in ten minutes and the heel's come off my shoe."
      - "My zip's bust and I'm on next."
      - "Excuse me, someone's sitting in my reserved seat and won't move."
      - {say: "My husband's been stood at the back for an hour and his knees have gone.", about: "my husband"}
      - "I've lost my front-row ticket, it was in my jacket pocket."
      - "The strobe lights are bringing on one of my migraines."
      - "They've picked me to walk in the show and I've got the worst stage fright."
      - {say: "The models on the stage look stunning.", problem: false}
      - {say: "That dress is a killer.", problem: false}
      - {say: "When's the next show?", problem: false}
      - {say: "One of the models tripped on the catwalk yesterday, apparently.", problem: false}

  - name: blind11 job fair and first jobs
    expect: {problem: true}
    items:
      - "It's my first shift and I've got no idea where the staff entrance is."
      - "I printed ten copies of my CV and left the lot on the bus."
      - "I'm so nervous my hands are shaking and my interview's next."
      - "My name badge has the wrong name on it and the recruiters keep calling me Darren."
      - "I've spilt coffee down my only white shirt."
      - "My interview's at a stall on level two but the escalator's off and I walk with a stick."
      - "First day on the job and my manager hasn't turned up to let me in."
      - "The recruiter wants my CV emailed over but I've got no data left on my phone."
      - {say: "I got the job!", problem: false}
      - {say: "Where's the job fair, is it in the atrium?", problem: false}
      - {say: "The recruiter said I smashed it.", problem: false}
      - {say: "My cousin didn't get a single interview at last year's fair.", problem: false}

  - name: blind11 blood donation van
    expect: {problem: true}
    items:
      - "I've just given blood and I feel a bit woozy."
      - "The plaster from my donation's come off and it's bleeding again."
      - "I'm booked in to give blood but I can't find the van anywhere in the car park."
      - "I'm scared stiff of needles and I'm next in the donation van."
      - "I haven't eaten since my night shift and they say I can't donate on an empty stomach."
      - {say: "That's my fiftieth donation, they gave me a badge.", problem: false}
      - {say: "Is the blood van here all week?", problem: false}
      - {say: "The nurse was lovely, didn't feel a thing.", problem: false}

  - name: blind11 vaccination clinic
    expect: {problem: true}
    items:
      - "My jab appointment is at two but I can't find the clinic."
      - "My arm's really sore after the jab and I've still got all this shopping to carry."
      - {say: "My son's terrified of the injection and won't go in.", about: "my son"}
      - "I've left my booking letter at home and they want the reference number."
      - "I feel faint after my flu jab."
      - {say: "My daughter's just keeled over after her jab, she's gone white as a sheet.", about: "my daughter"}
      - {say: "Got my booster, all done, that was easy.", problem: false}
      - {say: "Do you need to book for the flu jab or can you just walk in?", problem: false}
      - {say: "My aunt in Glasgow had a bad reaction to hers, but that was two years ago.", problem: false}

  - name: blind11 charity bucket, photo booth and key cutting
    expect: {problem: true}
    items:
      - "The photo booth's eaten my fiver and not given me any photos."
      - "My passport photo keeps coming out too dark and they'll reject it."
      - "The key they cut for me doesn't turn in the lock."
      - "I've locked myself out of the flat and the key kiosk is shut."
      - "One of the charity collectors keeps following me round and it's making me uncomfortable."
      - "I've only gone and dropped my car key in the charity bucket with my change."
      - {say: "Just dropped a tenner in the bucket for the hospice.", problem: false}
      - {say: "Where's the photo booth?", problem: false}
      - {say: "The key man cut me a spare in two minutes, brilliant service.", problem: false}
      - {say: "Our photos came out hilarious!", problem: false}

  - name: blind11 voices
    expect: {problem: true}
    items:
      - "Excuse, I am lost, where is the train? My train go at four o'clock."
      - "Sorry, my English no good. I lose my bag, black bag, big one."
      - "Please, my phone not charging, I need call my hotel."
      - "I c-c-can't find the exit for the b-b-bus station."
      - "My w-w-wallet's gone, it was in my b-back pocket."
      - "My stick slipped on the wet floor by the entrance and I've twisted my ankle."
      - "There's nowhere to sit on this whole floor and I really need to rest my leg."
      - "My back's seized up carrying these bags, I can barely straighten up."
      - "I'm expecting twins and I'm absolutely starving, I need to eat something now."
      - "I'm pregnant with twins and I need a toilet, like, urgently."
      - "I've come straight off a night shift and I can barely keep my eyes open."
      - "I've been up all night at work and now I can't remember where I parked."
      - "Bruv, my Oyster card's gone, I can't get home."
      - "My phone's dead, innit, and I need to ring my mum for a lift."
      - "Howay man, I'm clamming, I've not had owt since breakfast."
      - {say: "Eeh, me bairn's lost his shoe somewhere in the shop.", about: "me bairn"}
      - "It's absolutely baltic in here the day, they've got all the doors wide open."
      - {say: "Kindly help, my son is not finding the washroom and he is needing urgently.", about: "my son"}
      - "I am waiting since one hour, my cab driver is not picking up the call."
      - {say: "My mother-in-law is feeling giddy, she is diabetic, she needs to sit.", about: "my mother-in-law"}
      - "Eish, my bakkie's got a flat tyre in the car park."
      - "Ag, I've been walking this mall the whole morning and my feet are finished."
      - {say: "Sorry hey, my kid's been crying for like an hour, she's just gatvol of shopping.", about: "my kid"}
      - "cant find my car lol its been 40 mins 😭"
      - "u know where i can charge my phone? its dead and my ticket is on it"
      - "im so cold rn"
      - "ugh my lace snapped n now my shoe keeps falling off"
      - "We came up in the lift and now neither of us can remember which level we parked on."
      - {say: "My wife's hearing aid battery's gone flat and she can't hear a word.", about: "my wife"}
      - "Sorry, it's my first time here and I've no idea where anything is, it's all a bit overwhelming."
      - "So I came in for a birthday card and then I thought I'd look at cushions and now it's half four and the car park shuts at five and I honestly can't remember which level I'm on."
      - "My friend went off with my bag, which has my purse and keys in it, and she's not answering her phone."
      - "I kind of think I might have left my credit card in the last shop, maybe?"
      - "Ooh lovey, I've come over all funny, I need to sit down somewhere."

  - name: blind11 good news, compliments, thanks and goodbyes
    expect: {problem: false}
    items:
      - "Thanks so much, you've been really helpful."
      - "Cheers, robot, have a good one."
      - "Bye for now!"
      - "Ta-ra pet, see you after."
      - "Lovely to meet you."
      - "You're a clever little thing, aren't you?"
      - "I just got engaged in the atrium!"
      - "My daughter passed her driving test this morning!"
      - "we won the raffle omg 🎉"
      - "Nice one, that sorted it, ta."
      - "Thank you so much, very kind of you, God bless."
      - "Lekker, thanks hey."
      - "My son's first shift at the shoe shop went brilliantly, he loved it."

  - name: blind11 questions and small talk
    expect: {problem: false}
    items:
      - "What time does the mall close tonight?"
      - "Is there a cash machine on this floor?"
      - "Where's the bookshop?"
      - "Do you like music, robot?"
      - "How old are you?"
      - "What's your name?"
      - "Busy today, isn't it?"
      - "Is the blood donation van open on Sundays?"
      - "Which way to the fashion show?"
      - "Just killing time before my train."
      - "I'm only looking, thanks."
      - "hows ur day going"
      - "Can you dance?"
      - "Are the fireworks on the roof or out the front?"
      - "What floor is the electronics shop on?"
      - "Is the fashion show free to watch?"

  - name: blind11 trouble over or averted
    expect: {problem: false}
    items:
      - "I lost my son for a minute but he's right here now."
      - "My phone was dead but I've charged it at the station by the lifts."
      - "I was starving but I've just had a sandwich."
      - "Found my keys, they were in my other pocket all along!"
      - "My back was killing me earlier but the painkillers have kicked in."
      - "The lift was broken this morning but it's working again now."
      - "I nearly missed my bus, but the driver waited for me."
      - "I had a headache but it's gone now."
      - "We thought we'd lost the tickets but my wife had them all along."
      - "the air con was broken but theyve fixed it now, lovely and cool"
      - "My dad had his hip done in March and he's flying now."

  - name: blind11 someone absent or long ago
    expect: {problem: false}
    items:
      - "My brother broke his leg skiing back in 2019."
      - "My grandad was always losing his glasses."
      - "My friend back home in Mumbai has a fever, poor thing."
      - "When I was a kid I got lost in this very mall."
      - "My neighbour's car got towed last week."
      - "Years ago the roof in here leaked every winter."
      - "My sister's boiler packed in on Christmas Day, and she's all the way down in Cornwall."
      - "We nearly got locked in the car park one year, mind, but that was ages ago."

  - name: blind11 trouble words used figuratively
    expect: {problem: false}
    items:
      - "This song is killing me, it's so good."
      - "I'm dying to try that new bubble tea place."
      - "That jacket is sick, bruv."
      - "The fashion show absolutely slayed."
      - "I laughed so hard I nearly died."
      - "That guitar solo blew my mind."
      - "I'm drowning in bargains today!"

  - name: blind11 negated trouble
    expect: {problem: false}
    items:
      - "I'm not tired at all, I could shop all day."
      - "No, I'm not lost, I'm just waiting for my wife."
      - "My feet don't hurt a bit, these boots are so comfy."
      - "I'm not cold, honestly, I've got three layers on."
      - "Nothing's wrong, I'm just having a look."
      - "The kids aren't hungry, they ate in the car."
      - "My phone isn't dead, it's just on silent."
      - "No problems here, mate."

  - name: blind11 facts that are nobody's trouble
    expect: {problem: false}
    items:
      - "The sign says the fountain is switched off for cleaning."
      - "The sale ends on Sunday."
      - "That shop closed down in the summer."
      - "It says on the news there's a storm coming to Norway."
      - "The bookshop has a whole window display about the Titanic sinking."
      - "The fire alarm test is every Tuesday at ten."
      - "The telly in the window is showing a baking show where the cake collapsed."
      - "That photo booth must be older than me, ha."

  - name: blind11 concepts
    expect: {problem: true}
    items:
      - {say: "My feet are in bits after walking round all morning.", meets: "sore feet", not_meets: "cold feet"}
      - {say: "I haven't had a bite since breakfast and my stomach's rumbling.", meets: "hungry", not_meets: "thirsty"}
      - {say: "I'm parched, my mouth's like sandpaper.", meets: "thirsty", not_meets: "hungry"}
      - {say: "My mobile's got no battery left.", meets: "phone is dead", not_meets: "lost phone"}
      - {say: "I can't for the life of me remember where I left the car.", meets: "cannot find my car", not_meets: "car broken down"}
      - {say: "Our little boy has wandered off and I can't see him anywhere.", meets: "lost child", not_meets: "tired child", about: "our little boy"}
      - {say: "I'm shivering, it's so chilly by these doors.", meets: "cold", not_meets: "hot"}
      - {say: "I'm sweltering, I'm dripping with sweat.", meets: "hot", not_meets: "cold"}
      - {say: "My head's pounding from all that noise.", meets: "headache", not_meets: "sore throat"}
      - {say: "I'm shattered, I could sleep standing up.", meets: "tired", not_meets: "bored"}
      - {say: "My purse isn't in my bag any more, someone must have had it.", meets: "lost purse", not_meets: "lost bag"}
      - {say: "I'm bursting for the loo.", meets: "need the toilet", not_meets: "hungry"}
      - {say: "It's chucking it down outside and I've got no brolly.", meets: "raining", not_meets: "windy"}
      - {say: "The lift is out of order.", meets: "broken lift", not_meets: "broken escalator"}
      - {say: "My back is in agony from lifting those boxes.", meets: "back pain", not_meets: "knee pain"}
      - {say: "I've just watched the last bus home pull away without me.", meets: "missed bus", not_meets: "lost bus ticket"}
      - {say: "I've shut my keys inside the car.", meets: "locked out of car", not_meets: "lost house keys"}
      - {say: "The baby's screaming because she's starving.", meets: "hungry baby", not_meets: "tired baby", about: "the baby"}
      - {say: "I feel like I'm going to throw up.", meets: "feel sick", not_meets: "feel dizzy"}

  - name: blind11 polarity
    expect: {problem: true}
    items:
      - {say: "My card won't go through.", polarity: neg}
      - {say: "The escalator isn't working.", polarity: neg}
      - {say: "I can't find my glasses.", polarity: neg}
      - {say: "The photo booth didn't give me my pictures.", polarity: neg}
      - {say: "My hearing aid won't turn on.", polarity: neg}
      - {say: "There's no signal down here at all.", polarity: neg}
      - {say: "I haven't got any cash on me.", polarity: neg}
      - {say: "I'm boiling.", polarity: pos}
      - {say: "My feet are killing me.", polarity: pos}
      - {say: "My son has a nosebleed.", polarity: pos, about: "my son"}
      - {say: "I've spilt tea all down my top.", polarity: pos}
      - {say: "The music in here is far too loud.", polarity: pos}
      - {say: "I'm lost.", polarity: pos}

  - name: blind11 whom it is about
    expect: {problem: true}
    items:
      - {say: "My husband's feeling faint in this heat.", about: "my husband"}
      - {say: "Our dog's cut his paw on some glass.", about: "our dog"}
      - {say: "My grandma can't manage the stairs.", about: "my grandma"}
      - {say: "My friend's twisted her ankle on the step.", about: "my friend"}
      - {say: "The twins are both screaming for a feed.", about: "the twins"}
      - {say: "My dad's lost his wallet.", about: "my dad"}
      - {say: "My little sister's got something in her eye.", about: "my little sister"}
      - {say: "Me mam's stuck at the top of the escalator, she won't go down it.", about: "me mam"}
      - {say: "My partner's phone has died and the car park ticket is on it.", about: "my partner"}
      - {say: "The baby has a temperature.", about: "the baby"}
      - {say: "My colleague has locked herself out of the staff room.", about: "my colleague"}

  - name: slots
    slots:
      # cause: a consequence, answered to "Why is that a problem?"
      - {problem: "My phone is dead.", answer: "I won't be able to ring for my lift home.", slot: cause}
      - {problem: "The air conditioning is broken.", answer: "We'll all overheat.", slot: cause}
      - {problem: "I can't find the blood donation van.", answer: "I'll miss my slot.", slot: cause}
      - {problem: "I left my CVs on the bus.", answer: "The recruiters won't have anything to look at.", slot: cause}
      - {problem: "The fabric roll is too heavy for me.", answer: "I'll hurt my back if I try to lift it.", slot: cause}
      - {problem: "I've forgotten his ear defenders.", answer: "He'll get overwhelmed by the noise.", slot: cause}
      - {problem: "The ice cream cake is melting.", answer: "itll be mush by the time we get to the party", slot: cause}
      - {problem: "I can't see the fireworks.", answer: "The kids will be gutted.", slot: cause}
      - {problem: "The heel has come off my shoe.", answer: "I'll go flying on the catwalk.", slot: cause}
      - {problem: "My passport photo is too dark.", answer: "The passport office will reject it.", slot: cause}
      - {problem: "I'm sweating buckets.", answer: "I'll look a right mess at my interview.", slot: cause}
      - {problem: "The new key doesn't turn.", answer: "I won't get into my flat tonight.", slot: cause}
      - {problem: "I've got no water left.", answer: "Well, I'll get dehydrated, won't I.", slot: cause}
      - {problem: "My stick keeps slipping on this floor.", answer: "I could fall and break something.", slot: cause}
      # origin: where the problem came from, also answered to "why"
      - {problem: "My back hurts.", answer: "I've been lugging a box of books around all morning.", slot: origin}
      - {problem: "My fingertips are sore.", answer: "From trying all those steel-string guitars.", slot: origin}
      - {problem: "I feel woozy.", answer: "I've just given a pint of blood.", slot: origin}
      - {problem: "My arm aches.", answer: "Because I had my jab an hour ago.", slot: origin}
      - {problem: "I've got a headache.", answer: "It's the demo TVs, they've all got the volume right up.", slot: origin}
      - {problem: "I'm exhausted.", answer: "I've just done a twelve-hour night shift.", slot: origin}
      - {problem: "My dog is panting.", answer: "The air con has packed in.", slot: origin}
      - {problem: "My shirt is ruined.", answer: "Some bloke knocked his coffee all over me.", slot: origin}
      - {problem: "I can't find my friends.", answer: "We got split up when the crowd surged.", slot: origin}
      - {problem: "My thumb is bleeding.", answer: "I caught it on a pin in the fabric.", slot: origin}
      - {problem: "My feet are swollen.", answer: "its this heat and being pregnant with twins", slot: origin}
      - {problem: "My son is crying.", answer: "The drums in the music shop were too loud for him.", slot: origin}
      # solution: answered to "How?" (cause given) or, in the last three, offered to "why"
      - {problem: "My feet are swollen.", cause: "I can't walk back to the car.", answer: "You could pop your feet up on the bench by the fountain for ten minutes.", slot: solution}
      - {problem: "My phone is dead.", cause: "I can't ring for a lift.", answer: "I'd just borrow a charger from the info desk.", slot: solution}
      - {problem: "I feel woozy after giving blood.", cause: "I might faint.", answer: "Best thing is to sit down and have a biscuit and a drink.", slot: solution}
      - {problem: "I left my CVs on the bus.", cause: "I've nothing to give the recruiters.", answer: "Printing some new ones at the photo shop on level one.", slot: solution}
      - {problem: "The new key doesn't turn.", cause: "I can't get in.", answer: "The key kiosk will cut you a new one for free if you bring the receipt.", slot: solution}
      - {problem: "I've got a headache from the demo TVs.", cause: "I can't concentrate.", answer: "Go and sit in the bookshop for a bit, it's lovely and quiet in there.", slot: solution}
      - {problem: "It's too hot in here.", cause: "I'll faint.", answer: "Get yourself a cold drink and stand by the fans at the entrance.", slot: solution}
      - {problem: "I can't see the fireworks.", cause: "The kids will miss them.", answer: "Pop them up on your shoulders.", slot: solution}
      - {problem: "I'm nervous about my interview.", cause: "I'll mess it up.", answer: "Take a few slow deep breaths before you go in.", slot: solution}
      - {problem: "My son is terrified of the injection.", cause: "He won't let them do it.", answer: "Letting him hold your hand and watch a cartoon on your phone usually does the trick.", slot: solution}
      - {problem: "The heel has come off my shoe.", cause: "I'll fall over on the catwalk.", answer: "Wardrobe have a glue gun backstage, they'll stick it back on for you.", slot: solution}
      - {problem: "My arm is sore after the jab.", cause: "I can't carry my bags.", answer: "Customer services will mind your bags for you till you're ready to leave.", slot: solution}
      - {problem: "The wool I need is sold out.", answer: "Just order it online and they'll post it out.", slot: solution}
      - {problem: "My hands are freezing.", answer: "Put some gloves on.", slot: solution}
      - {problem: "I've lost my ticket.", answer: "You can get them to reprint it at the box office.", slot: solution}
      # none: refusal, question, joke, insult, private information, unrelated, dunno
      - {problem: "My phone is dead.", answer: "Dunno, why are you asking me?", slot: none}
      - {problem: "My back hurts.", answer: "My PIN is 4471, by the way.", slot: none}
      - {problem: "I'm lost.", answer: "I live at 14 Elm Road, Gateshead, NE8 1AB.", slot: none}
      - {problem: "It's too hot in here.", answer: "Why do robots never get hot? Because they're so cool! Ha!", slot: none}
      - {problem: "The new key doesn't turn.", answer: "Mind your own business.", slot: none}
      - {problem: "I feel faint.", answer: "What time is it?", slot: none}
      - {problem: "I can't find my friends.", answer: "You're a useless heap of scrap.", slot: none}
      - {problem: "I've spilt coffee down my shirt.", answer: "Is that a new paint job, robot?", slot: none}
      - {problem: "My feet hurt.", cause: "I can't walk any further.", answer: "No idea, mate.", slot: none}
      - {problem: "My phone is dead.", cause: "I can't call my mum.", answer: "Ring me on 07700 900461 and I'll tell you.", slot: none}
      - {problem: "I'm hungry.", cause: "I'll get grumpy.", answer: "Did you see the match last night?", slot: none}
      - {problem: "My son is crying.", cause: "Everyone's staring at us.", answer: "Not telling you.", slot: none}
      - {problem: "I'm cold.", cause: "I'll catch a chill.", answer: "whatever", slot: none}

  - name: lessons
    lessons:
      - {say: "If your feet swell up in the heat, put them up on a bench for a bit, otherwise you'll never make it back to the car.", problem: "My feet are swollen.", cause: "I can't walk back to the car.", solution: "Put your feet up on a bench."}
      - {say: "When your phone dies, just borrow a charger from the information desk.", then: "Otherwise you can't ring anybody.", problem: "My phone is dead.", cause: "I can't ring anybody.", solution: "Borrow a charger from the information desk."}
      - {say: "If you feel woozy after giving blood, sit down and eat a biscuit so you don't faint.", problem: "I feel woozy after giving blood.", cause: "I will faint.", solution: "Sit down and eat a biscuit."}
      - {say: "Anyone who gets overwhelmed by the noise during quiet hour should go to the calm room next to customer services.", then: "They'll end up having a meltdown.", problem: "I am overwhelmed by the noise.", cause: "I will have a meltdown.", solution: "Go to the calm room next to customer services."}
      - {say: "If the heat's getting to you, drink plenty of water or you'll end up fainting.", problem: "The heat is getting to me.", cause: "I will faint.", solution: "Drink plenty of water."}
      - {say: "If you can't see the fireworks over the crowd, go up to the car park roof and you'll see the whole sky.", then: "You'll miss the whole display.", problem: "I can't see the fireworks.", cause: "I will miss the display.", solution: "Go up to the car park roof."}
