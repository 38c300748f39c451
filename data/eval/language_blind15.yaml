# Language evaluation set "blind15".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md. No code, data, lexicons, tests, other evaluation
# sets or READMEs of the project were opened, and the system was not run while writing it.
#
# Settings (all new for this set; Christmas Eve / Christmas Day in the mall): a laundrette,
# a tattoo and piercing studio, the mall swimming pool and its changing rooms, a cash machine,
# the information desk, a VR experience, the massage chairs, the indoor market (fish counter
# and butcher, turkey collection), a pottery-painting cafe, a cake-decorating class, the
# Christmas Day community lunch, a lift and escalator breakdown, a radio roadshow, the
# nursing/feeding room, a flat-pack furniture collection point, the mall chess club and a
# karaoke bar.
#
# Speakers: plain standard English, texting style (no apostrophes, "u", "n", "2nite", "b4"),
# typos, Scouse, Geordie, Glaswegian, Irish, Caribbean (Jamaican patois), Indian English,
# South African English, learners of English with broken grammar, hedges and rambling
# multi-sentence complaints, sarcasm, two troubles at once, children, a speaker with a
# stammer written out, older formal speakers, and carers speaking for someone.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here
#                    with them, here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk,
#                    trouble already over or averted, trouble of someone absent or long ago,
#                    figurative trouble words ("killing it", "dying to"), negated trouble
#                    ("nothing wrong"), facts nobody is troubled by, thanks and goodbyes.
#   about:          whose problem it is, as said, given only when it is a companion's
#                   (the speaker's own problems carry no `about`).
#   polarity:       given only where it is clear: neg = the trouble is stated as a negation
#                   ("won't", "can't", "isn't", "no ... left"); pos = a plain affirmative
#                   trouble state ("too rough", "dripping", "freezing"). Items whose trouble
#                   is a failure word without negation ("broken", "stuck", "swallowed") or
#                   mixes both are left without polarity.
#   concepts:       meets = a concept the utterance is an instance of; not_meets = a near-miss
#                   concept (shares words or setting) that it is NOT an instance of.
#   slots:          the answer to "Why is that a problem?" (no cause given): cause = a
#                   consequence of the problem, origin = where the problem came from,
#                   solution = a volunteered fix, none = refusal, joke, insult, private
#                   information (phone numbers, PINs, card numbers, addresses), unrelated talk,
#                   "dunno", or a question back. With a cause given, the answer is to
#                   "How can it be solved?": solution or none.
#   lessons:        problem, cause and solution are given as they are worded in the lesson.
# When in doubt about a label, the item was left out.

sections:
  - name: "blind15 laundrette"
    expect: {problem: true}
    items:
      - "The dryer's taken my two quid and the drum's not even turning."
      - "been in this dryer 40 mins and my towels r still soakin"
      - {say: "The washing machine won't open and my work uniform's in it, I'm on shift at six.", polarity: neg}
      - {say: "The change machine won't take my tenner, it keeps spitting it back out.", polarity: neg}
      - "Somebody's left their stuff in the only free dryer and I've been waiting half an hour for it."
      - "All my white shirts have come out pink, someone must have left a red sock in the machine."
      - {say: "Me mam's been sat here two hours waitin on the machines and her legs are killin her.", about: "me mam"}
      - {say: "There's no powder left in the vending machine and I've got a full load to do.", polarity: neg}
      - {say: "The dryer was eating my coins earlier but the man gave me a refund, all sorted.", problem: false}
      - {say: "Is the laundrette open on Christmas Day?", problem: false}
      - {say: "Nothing wrong with the machines, I'm just waiting for my duvet.", problem: false}
      - {say: "My flatmate's washing machine flooded the kitchen back in March, nightmare that was.", problem: false}
      - {say: "Honestly the laundrette's dead cosy on a cold night, I love it in here.", problem: false}
      - {say: "That's me done, ta-ra now.", problem: false}

  - name: "blind15 tattoo and piercing studio"
    expect: {problem: true}
    items:
      - {say: "My new tattoo is stinging like mad.", polarity: pos}
      - "i got my nose pierced an hour ago n its still bleedin a bit"
      - {say: "My daughter's here with me, her new ear piercing has gone all red and she's crying.", about: "my daughter"}
      - {say: "They can't fit me in till January and I wanted it done for Christmas.", polarity: neg}
      - "Ive been sat in this waiting room 2 hrs and my appointment was at 1"
      - "The cling film's come off my arm and the fresh tattoo is rubbing on my sleeve."
      - "I'm feeling a bit faint after the needle, is there somewhere I can sit?"
      - "I've lost the ball off my tongue bar, it's gone down the sink."
      - {say: "That's a sick tattoo, mate, who did it?", problem: false}
      - {say: "My cousin's tattoo got infected on holiday in Ayia Napa years ago.", problem: false}
      - {say: "I was dead nervous but it didn't hurt at all in the end.", problem: false}
      - {say: "How much is a helix piercing?", problem: false}
      - {say: "I'm dying to get my first tattoo when I turn eighteen.", problem: false}

  - name: "blind15 swimming pool and changing rooms"
    expect: {problem: true}
    items:
      - {say: "The water's absolutely freezing today, my lips are going blue.", polarity: pos}
      - {say: "The locker won't give me my pound back.", polarity: neg}
      - "Ive lost my locker key somewhere in the pool"
      - "The hair dryers in the changing room don't work and my hair's dripping down my back."
      - "Me goggles are steamin up, man, I cannot see owt."
      - {say: "My little lad here's got chlorine in his eyes and they're stinging him.", about: "my little lad"}
      - "Someone's nicked my towel off the bench."
      - "The changing room floor is filthy, there's hair and plasters everywhere."
      - "Excuse me, I am not finding the family changing room and my baby is getting cold."
      - {say: "The pool shuts at four on Christmas Eve.", problem: false}
      - {say: "I was freezing in there but I'm toasty now with a hot chocolate.", problem: false}
      - {say: "Swam forty lengths, that's a new record for me!", problem: false}
      - {say: "Do you have to wear a swim cap here?", problem: false}
      - {say: "My knees aren't sore at all, the water's great for them.", problem: false}
      - {say: "Bye robot, merry Christmas!", problem: false}

  - name: "blind15 cash machine"
    expect: {problem: true}
    items:
      - "The cash machine's swallowed my card."
      - "The m-m-machine k-kept my c-card and I n-need it for the b-bus home."
      - "The hole in the wall's run out of money."
      - {say: "It won't let me take out more than two hundred and I've got to pay the caterer today.", polarity: neg}
      - "this atm is charging £2.50 a go, daylight robbery and I need cash"
      - "The screen's frozen with my card still in it."
      - "The screen's that dim I can't read it without my glasses, and I've left them in the car."
      - "Kindly help, the machine has deducted the amount from my account but the cash is not coming out."
      - {say: "Got my Christmas money out, no bother.", problem: false}
      - {say: "Is there a cash machine on this floor?", problem: false}
      - {say: "I thought it had swallowed my card but it was just slow, it came back out.", problem: false}
      - {say: "My grandad never trusted cash machines, he kept his money in a biscuit tin.", problem: false}
      - {say: "There's nothing wrong with my card, I'm just checking my balance.", problem: false}
      - {say: "Cheers for that, robot.", problem: false}

  - name: "blind15 information desk"
    expect: {problem: true}
    items:
      - "I've lost my husband, he's got my purse and his phone's switched off."
      - "The queue here is enormous and my bus goes in ten minutes."
      - "There's nobody on the desk and I've been waiting ages to hand in this wallet I found."
      - "My little girl's wandered off, she's five, she's got a red coat on."
      - "The map on the wall makes no sense, I cant find the toilets anywhere"
      - "Howzit, I've been walking in circles for ages, man, I can't find the way out to the car park."
      - "I wonder if you might assist me; I appear to have mislaid my reading glasses."
      - "The man at the desk does not speak Polish and my English is not so good, I need the bus to the airport."
      - {say: "What time does the mall close tonight?", problem: false}
      - {say: "Found my husband, he was in the pub all along, typical.", problem: false}
      - {say: "The lady at the desk was ever so helpful, thank you.", problem: false}
      - {say: "Where can I buy a gift card?", problem: false}
      - {say: "I've been coming here since 1985, seen it all change.", problem: false}
      - {say: "The announcement about a lost boy wasn't about mine, thank God, he's right here.", problem: false}

  - name: "blind15 VR experience"
    expect: {problem: true}
    items:
      - {say: "The headset's making me feel really sick.", polarity: pos}
      - "I'm dizzy as anything after that zombie one."
      - {say: "The headset won't fit over my glasses.", polarity: neg}
      - "the picture's all blurry in the left eye"
      - {say: "My son's just come out of the haunted house game and he won't stop shaking.", about: "my son"}
      - "I paid for twenty minutes and it cut out after five."
      - "This thing's pure mingin, the foam's aw sweaty fae the last guy."
      - "I walked into the wall in the game and banged my knee, it's throbbing."
      - {say: "That was unreal, I actually screamed!", problem: false}
      - {say: "I'm dying to try the rollercoaster one.", problem: false}
      - {say: "I got killed by the zombies three times, ha ha.", problem: false}
      - {say: "How old do you have to be to go in the VR?", problem: false}
      - {say: "I felt a bit queasy at first but it passed after a minute.", problem: false}
      - {say: "My brother threw up in one of these in Vegas years ago.", problem: false}

  - name: "blind15 massage chairs"
    expect: {problem: true}
    items:
      - {say: "This chair's way too rough on my back.", polarity: pos}
      - "It's taken my coins and it won't start."
      - "My hair's got caught in the rollers!"
      - "The chair's stuck lying back and I can't get out of it."
      - {say: "My husband's back has gone into spasm after that chair, he can hardly stand up.", about: "my husband"}
      - "sat in 1 of these chairs n now my neck is killin"
      - {say: "The remote for the chair doesn't do anything.", polarity: neg}
      - "Every chair's taken and my feet are in bits."
      - {say: "Ooh that was heavenly, my shoulders feel brand new.", problem: false}
      - {say: "My feet were killing me but the chair's sorted them right out.", problem: false}
      - {say: "How much for fifteen minutes?", problem: false}
      - {say: "My brother put his back out on one of these in Dubai last year.", problem: false}
      - {say: "I'm not sore at all, I just fancied a sit down.", problem: false}

  - name: "blind15 indoor market"
    expect: {problem: true}
    items:
      - {say: "My bag of prawns is dripping everywhere.", polarity: pos}
      - {say: "Ah no, me turkey order isn't ready and they said it'd be ready at ten.", polarity: neg}
      - {say: "The smell of the fish is making me feel sick.", polarity: pos}
      - "They've given me the wrong turkey, this one's tiny and I've twelve coming for dinner."
      - {say: "I can't carry this ham and the sprouts and the baby all at once.", polarity: neg}
      - "Mi cyaan find no saltfish inna dis whole market, an mi need it fi di mornin."
      - "I slipped on the wet floor by the fish stall and my wrist really hurts."
      - "The queue for the butcher goes right out the door and my parking ticket runs out in ten minutes."
      - {say: "Got the last goose in the market, get in!", problem: false}
      - {say: "The butcher threw in some free sausages, lovely man.", problem: false}
      - {say: "Do they sell oysters here?", problem: false}
      - {say: "It smells a bit fishy but that's a fish market for you, I don't mind.", problem: false}
      - {say: "I nearly dropped the turkey but I caught it, phew.", problem: false}

  - name: "blind15 pottery-painting cafe"
    expect: {problem: true}
    items:
      - "My paint's gone all streaky on this mug."
      - "i got blue paint all over my new dress and mummy will be cross"
      - "They said my bowl won't be fired until after New Year but it's a Christmas present."
      - "The brush has gone hard and I can't paint the fine bits."
      - "I've dropped my mug and the handle's snapped off."
      - {say: "There's no white paint left on our table.", polarity: neg}
      - {say: "My granddaughter's got glaze all up her arms and it won't come off.", about: "my granddaughter"}
      - {say: "It's so hot in here by the kiln, I'm sweating buckets.", polarity: pos}
      - {say: "Look at my reindeer plate, isn't it gorgeous?", problem: false}
      - {say: "I messed up the first one but the lady gave me a fresh mug, all good now.", problem: false}
      - {say: "How long do they take to fire?", problem: false}
      - {say: "My mate's killing it with her sgraffito, she's a natural.", problem: false}
      - {say: "It doesn't matter that it's wonky, it's for my nan and she'll love it.", problem: false}

  - name: "blind15 cake-decorating class"
    expect: {problem: true}
    items:
      - "My icing keeps sliding off the cake."
      - "Ma fondant's aw crackin at the edges, it's a pure nightmare."
      - "The piping bag's burst all over my hands."
      - {say: "I can't get the buttercream smooth no matter what I do.", polarity: neg}
      - "My sponge has sunk right in the middle."
      - "my icing is very soft, the decorations is sinking inside it"
      - {say: "My hands are shaking too much to do the writing on top.", polarity: pos}
      - "We've run out of edible glitter at my station and the teacher's busy."
      - {say: "My snowman came out dead cute, look!", problem: false}
      - {say: "I'm not bothered if it's messy, it's getting eaten anyway.", problem: false}
      - {say: "Is the class two hours or three?", problem: false}
      - {say: "My mum's cakes always sank when I was a kid, bless her.", problem: false}
      - {say: "The teacher trained in Paris, you know.", problem: false}

  - name: "blind15 Christmas Day community lunch"
    expect: {problem: true}
    items:
      - {say: "I cannot hear a word anyone is saying over that music.", polarity: neg}
      - "My dinner's stone cold, they brought it out ages ago."
      - "I've no way of getting home, the buses don't run today."
      - "Di chair dem too low, mi knee cyaan manage fi get up."
      - {say: "Dad's with me, he's diabetic and there's nothing on the pudding table he can have.", about: "Dad"}
      - {say: "It's really draughty by this door and I'm shivering.", polarity: pos}
      - "There's no vegetarian dinner left and I've not eaten since yesterday."
      - {say: "My paper crown keeps slipping down over my eyes.", polarity: pos}
      - {say: "Merry Christmas, robot! Lovely spread this year.", problem: false}
      - {say: "Best roast potatoes I've had in years.", problem: false}
      - {say: "I was dreading being on my own today but this has been wonderful.", problem: false}
      - {say: "My late husband used to carve the turkey every year.", problem: false}
      - {say: "Is there a raffle after the pudding?", problem: false}
      - {say: "Oh no, seconds on the trifle, however will I cope.", problem: false}

  - name: "blind15 lift and escalator breakdown"
    expect: {problem: true}
    items:
      - "Oh brilliant, escalator's broken again, just what I need with a double buggy."
      - {say: "The lift won't come, I've pressed it ten times.", polarity: neg}
      - {say: "He can't do stairs, he's in his chair, and the lift's out of order.", about: "he"}
      - "The escalator stopped dead and I've jarred my ankle."
      - "Eish, the escalator's packed up and I've got the pram with me."
      - "The lift stinks and the light's flickering, I'm not getting in that."
      - "My knees can't take these stairs with the lift broken."
      - "Th-the l-lift d-doors keep c-closing on m-me before I can g-get in."
      - {say: "When I was a kid I got my shoelace caught in this very escalator.", problem: false}
      - {say: "The lift was broken this morning but they've fixed it now.", problem: false}
      - {say: "I don't mind the stairs, keeps me fit.", problem: false}
      - {say: "Which floor is the food hall on?", problem: false}
      - {say: "The escalator's a bit slow but honestly it's no bother.", problem: false}
      - {say: "Thanks, see you.", problem: false}

  - name: "blind15 radio roadshow"
    expect: {problem: true}
    items:
      - {say: "I can't get through on the phone-in line, it's always engaged.", polarity: neg}
      - {say: "The speakers are so loud my ears are ringing.", polarity: pos}
      - {say: "My daughter's with me and she can't see the stage, we've been pushed right to the back.", about: "my daughter"}
      - "I'm squashed against the barrier and I can't breathe properly."
      - "my phone died b4 i could enter the comp and 2nite's the last chance"
      - "I've lost my mum in the crowd by the stage and she's got my coat."
      - "I've been stood here an hour for the signing and my legs are going."
      - "The smoke machine's set my asthma off."
      - {say: "They played my request! Shout out to our Shaz!", problem: false}
      - {say: "The DJ's absolutely killing it today.", problem: false}
      - {say: "What station is this?", problem: false}
      - {say: "I didn't win, but the hamper was only biscuits anyway, no loss.", problem: false}
      - {say: "I couldn't get through for ages but I'm on the list now.", problem: false}

  - name: "blind15 nursing and feeding room"
    expect: {problem: true}
    items:
      - "The baby won't latch, she keeps screaming."
      - "The nursing room's locked and there's no one about to open it."
      - {say: "There's no hot water to warm the bottle.", polarity: neg}
      - "Someone's been in the feeding room for forty minutes and I'm desperate."
      - "Please, where I can heat the milk? The baby is very hungry, he is crying."
      - "The chair in there is rock hard and I'm sore from the C-section."
      - "I'm leaking through my top and I didn't bring any pads."
      - {say: "My wife's trying to feed the baby but there's no privacy, the curtain's broken.", about: "my wife"}
      - {say: "The nursing room is lovely and quiet, thank you for showing me.", problem: false}
      - {say: "Is there a changing mat in there?", problem: false}
      - {say: "She fed beautifully and now she's fast asleep.", problem: false}
      - {say: "I couldn't find the feeding room earlier but a lady showed me.", problem: false}
      - {say: "My sister in Canada is struggling with breastfeeding, poor thing.", problem: false}

  - name: "blind15 flat-pack collection point"
    expect: {problem: true}
    items:
      - {say: "The wardrobe box won't fit in my car.", polarity: neg}
      - "They've given me the wrong colour drawers and I've waited an hour for them."
      - {say: "The box is too heavy to lift on my own.", polarity: pos}
      - {say: "My order number isn't coming up on the screen.", polarity: neg}
      - "One of the boxes is missing, we've only got three out of four."
      - "So I booked the slot for eleven, got here at quarter to, and it's now gone twelve and they still haven't called my number, and the car park's charging by the hour, so yeah."
      - "The trolley's got a wonky wheel and it keeps steering into the wall."
      - "The box is ripped open and my back's gone from lifting it."
      - {say: "Picked up my bookcase, smooth as anything.", problem: false}
      - {say: "Does the collection point open on Boxing Day?", problem: false}
      - {say: "The box was a bit big but it fitted with the seats down, no worries.", problem: false}
      - {say: "My ex could never build flat-pack, total disaster every time.", problem: false}
      - {say: "I'm not in a rush, I'll wait.", problem: false}
      - {say: "The wardrobe didn't fit in the car last time, so I've brought the van today.", problem: false}

  - name: "blind15 chess club"
    expect: {problem: true}
    items:
      - "My opponent keeps tapping the clock really hard and it's putting me off."
      - "The clock on our board has stopped working mid-game."
      - "The black knight's missing from this set, there's a salt pot instead."
      - {say: "I can't concentrate with the carol singers right outside the door.", polarity: neg}
      - "I regret to say that my opponent has been consulting his telephone throughout the game."
      - "that man keeps winning and he wont let me have a go on the big board"
      - "The light over this table is so dim I can't tell the black pieces from the squares."
      - {say: "My granddad's here and he can't see the pieces, he's left his glasses at home.", about: "my granddad"}
      - {say: "Checkmate in twelve moves, get in!", problem: false}
      - {say: "I got absolutely murdered in that game, great fun though.", problem: false}
      - {say: "What time does the chess club meet?", problem: false}
      - {say: "I lost on time, but it was a cracking game.", problem: false}
      - {say: "My brother in Cork plays online every night.", problem: false}

  - name: "blind15 karaoke bar"
    expect: {problem: true}
    items:
      - "The mic keeps cutting out halfway through my song."
      - "The words on the screen are behind the music."
      - "Me voice has gone, la, I've been belting Mariah all night."
      - "The booth's freezing, the air con's on full blast."
      - "We booked the room for eight and someone else is in it."
      - {say: "My mate's had too much and she's being sick in the loos.", about: "my mate"}
      - {say: "The tablet won't let me add any songs to the queue.", polarity: neg}
      - "Someone spilled a pint on my phone and now it won't turn on."
      - {say: "You're killing it on that mic, babe!", problem: false}
      - {say: "I'm dying to do Fairytale of New York.", problem: false}
      - {say: "Can we have the room till midnight?", problem: false}
      - {say: "Nobody's complaining, we're having a ball.", problem: false}
      - {say: "I lost my voice last Christmas singing this, but I'm grand tonight.", problem: false}

  - name: "blind15 concepts"
    expect: {problem: true}
    items:
      - {say: "The dryer's left all my towels damp.", meets: "damp washing", not_meets: "shrunk clothes"}
      - {say: "Me goggles keep steamin up.", meets: "foggy goggles", not_meets: "leaking goggles"}
      - {say: "The hole in the wall's run out of cash.", meets: "cash machine empty", not_meets: "card swallowed"}
      - {say: "My new tattoo keeps sticking to my shirt.", meets: "tattoo sticking to clothes", not_meets: "itchy tattoo"}
      - {say: "That headset's making me proper queasy.", meets: "feeling sick", not_meets: "headset too tight"}
      - {say: "This chair's pounding my spine far too hard.", meets: "massage too strong", not_meets: "massage chair not working"}
      - {say: "Me bag of prawns is leakin all over me.", meets: "leaking bag", not_meets: "heavy bag"}
      - {say: "The paint's gone all stripy on my bowl.", meets: "streaky paint", not_meets: "spilt paint"}
      - {say: "The icing's slipping down the sides of the sponge.", meets: "icing sliding off", not_meets: "burst piping bag"}
      - {say: "I can't hear myself think at this table with that music.", meets: "too noisy", not_meets: "hearing aid not working"}
      - {say: "The escalator's packed in and I've got the buggy.", meets: "broken escalator", not_meets: "broken buggy"}
      - {say: "The phone-in number is engaged every time I ring.", meets: "can't get through on the phone", not_meets: "phone battery flat"}
      - {say: "She keeps fussing and won't take the breast.", meets: "baby won't feed", not_meets: "baby won't sleep"}
      - {say: "The wardrobe box won't go in my boot.", meets: "box too big for the car", not_meets: "box too heavy to lift"}
      - {say: "The mic keeps dropping out mid-song.", meets: "microphone cutting out", not_meets: "song too high to sing"}
      - {say: "My locker key's gone down the drain in the showers.", meets: "lost locker key", not_meets: "locker won't lock"}
      - {say: "The queue at the info desk is going nowhere.", meets: "long queue", not_meets: "desk closed"}
      - {say: "My fingers are blue, this pool's baltic.", meets: "cold pool", not_meets: "crowded pool"}
      - {say: "My new nose stud's all red and throbbing.", meets: "sore piercing", not_meets: "piercing closed up"}
      - {say: "I've lugged this turkey from the butcher's and my arms are aching.", meets: "aching arms", not_meets: "turkey not ready"}

  - name: "slots"
    slots:
      # answer to "Why is that a problem?" (no cause given)
      - {problem: "The dryer's left my jeans damp.", answer: "They'll go mouldy in the bag.", slot: cause}
      - {problem: "My goggles keep fogging up.", answer: "I cant see the end of the pool lol", slot: cause}
      - {problem: "The cash machine is empty.", answer: "I won't be able to pay for the taxi home.", slot: cause}
      - {problem: "The VR headset makes me dizzy.", answer: "I'll fall over.", slot: cause}
      - {problem: "The escalator's broken.", answer: "Me nan'll never get up them stairs.", slot: cause}
      - {problem: "The queue at the info desk is massive.", answer: "I'll miss the start of the panto.", slot: cause}
      - {problem: "My tattoo keeps sticking to my shirt.", answer: "It'll rip the scab off when I take it off.", slot: cause}
      - {problem: "The music at lunch is too loud.", answer: "I cannot follow what anybody is saying, dear.", slot: cause}
      - {problem: "The wardrobe box won't fit in the car.", answer: "Ill have to hire a van and thats fifty quid", slot: cause}
      - {problem: "The baby won't settle.", answer: "She'll scream the whole bus ride home.", slot: cause}
      - {problem: "The dryer's left my jeans damp.", answer: "The fluff filter's totally clogged, nobody's emptied it.", slot: origin}
      - {problem: "The cash machine kept my card.", answer: "I typed my PIN in wrong three times.", slot: origin}
      - {problem: "My back aches.", answer: "I carried the turkey all the way from the butcher's.", slot: origin}
      - {problem: "The escalator's stopped.", answer: "Some kid pressed the red emergency button.", slot: origin}
      - {problem: "I feel sick.", answer: "I did the rollercoaster VR three times back to back.", slot: origin}
      - {problem: "My paint's gone streaky.", answer: "I put it on too thick in one go.", slot: origin}
      - {problem: "My icing's sliding off.", answer: "The cake was still warm when I iced it.", slot: origin}
      - {problem: "My new piercing is swollen.", answer: "I keep catching it on my scarf.", slot: origin}
      - {problem: "My goggles keep fogging up.", answer: "Doesn't matter, I'll just buy some anti-fog spray.", slot: solution}
      - {problem: "The cash machine's empty.", answer: "There's another one by the food hall, I'll try that.", slot: solution}
      - {problem: "The massage chair's too rough.", answer: "It's fine, I'll just turn it down.", slot: solution}
      - {problem: "My bag of prawns is leaking.", answer: "I'll ask the man for another bag.", slot: solution}
      - {problem: "The cash machine kept my card.", answer: "My PIN's 4471 if that helps.", slot: none}
      - {problem: "The escalator's broken.", answer: "Why do you care, you're a robot?", slot: none}
      - {problem: "My tattoo's itchy.", answer: "Dunno, it just is.", slot: none}
      - {problem: "The flat-pack box won't fit in the car.", answer: "I live at 22 Cranbrook Close if you want to bring it round.", slot: none}
      - {problem: "My goggles are fogging up.", answer: "Because you're a stupid tin of beans.", slot: none}
      - {problem: "The dryer's broken.", answer: "Because it's Christmas and the dryer's gone on strike, ha.", slot: none}
      - {problem: "I can't get through to the radio phone-in.", answer: "Just ring me back on 07700 900234.", slot: none}
      - {problem: "The karaoke mic's cutting out.", answer: "Did you see the darts last night?", slot: none}
      - {problem: "My opponent keeps banging the clock.", answer: "I'd rather not go into it.", slot: none}
      # with cause given: the answer to "How can it be solved?"
      - {problem: "The dryer leaves my clothes damp.", cause: "They'll smell musty.", answer: "By clearing the lint filter before you start.", slot: solution}
      - {problem: "My goggles fog up.", cause: "I can't see.", answer: "Rub a bit of baby shampoo on the lenses.", slot: solution}
      - {problem: "The cash machine is empty.", cause: "I can't pay at the market.", answer: "Use the one inside the supermarket, it's always got money.", slot: solution}
      - {problem: "The VR makes me queasy.", cause: "I'll be sick.", answer: "Pick the slow games and keep your eyes on the horizon.", slot: solution}
      - {problem: "The escalator's out.", cause: "I can't get the pram up.", answer: "Theres a lift round the back by the toilets", slot: solution}
      - {problem: "The info desk queue is huge.", cause: "I'll miss my bus.", answer: "Just ask one of the security guards, they know everything.", slot: solution}
      - {problem: "My tattoo sticks to my top.", cause: "It'll pull the scab.", answer: "Wear something loose and cotton over it.", slot: solution}
      - {problem: "I can't hear anyone at the lunch table.", cause: "I'll feel left out.", answer: "Ask the volunteers to turn the music down, they're very kind.", slot: solution}
      - {problem: "My icing slides off.", cause: "The cake will look a mess.", answer: "Pop it in the fridge for ten minutes first.", slot: solution}
      - {problem: "The box won't fit in my car.", cause: "I'll have to come back.", answer: "Pay the fiver for home delivery.", slot: solution}
      - {problem: "The baby won't settle.", cause: "She'll cry all the way home.", answer: "Walk her up and down and hum to her.", slot: solution}
      - {problem: "The mic keeps cutting out.", cause: "Nobody can hear me.", answer: "Ask the bar staff for fresh batteries.", slot: solution}
      - {problem: "The dryer leaves my clothes damp.", cause: "They'll smell.", answer: "No idea, mate.", slot: none}
      - {problem: "The cash machine kept my card.", cause: "I can't buy the presents.", answer: "My card number's 4929 1234 5678 9012, you sort it.", slot: none}
      - {problem: "The escalator is broken.", cause: "I can't get upstairs.", answer: "Why don't you carry me up, tin man?", slot: none}
      - {problem: "My goggles fog up.", cause: "I can't see.", answer: "Grow gills, ha ha.", slot: none}
      - {problem: "The VR makes me sick.", cause: "I'll throw up.", answer: "What's it to you?", slot: none}
      - {problem: "The queue is massive.", cause: "I'll miss my bus.", answer: "Shut up, you useless heap of scrap.", slot: none}
      - {problem: "I can't get through to the phone-in.", cause: "I'll miss the prize.", answer: "Text me the answer on 07700 900877.", slot: none}
      - {problem: "My icing slides off.", cause: "It looks a mess.", answer: "Couldn't tell you, love, it's my first time doing this.", slot: none}
      - {problem: "The massage chair is too rough.", cause: "I'll be bruised.", answer: "I'm not getting into that with a robot.", slot: none}
      - {problem: "The box won't fit in the car.", cause: "I'll have to come back.", answer: "Is the Christmas market still open?", slot: none}
      - {problem: "My bag of prawns is leaking.", cause: "My coat will stink.", answer: "Did you know a prawn's heart is in its head?", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If the dryer leaves your washing damp, it'll smell musty, so clean the fluff filter before you start.", problem: "dryer leaves your washing damp", cause: "it'll smell musty", solution: "clean the fluff filter before you start"}
      - {say: "When your goggles steam up you can't see where you're going, so rub a drop of baby shampoo on the lenses.", problem: "goggles steam up", cause: "you can't see where you're going", solution: "rub a drop of baby shampoo on the lenses"}
      - {say: "The massage chairs upstairs are way too rough.", then: "You end up bruised, so turn the dial down to one before you sit.", problem: "massage chairs upstairs are way too rough", cause: "you end up bruised", solution: "turn the dial down to one before you sit"}
      - {say: "If the info desk queue is huge you'll miss your bus, so use the touch screen by the north doors instead.", problem: "info desk queue is huge", cause: "you'll miss your bus", solution: "use the touch screen by the north doors instead"}
      - {say: "Me icing keeps slidin off the cake.", then: "It ends up a right mess, so I stick the sponge in the fridge for ten minutes first.", problem: "icing keeps slidin off the cake", cause: "it ends up a right mess", solution: "stick the sponge in the fridge for ten minutes first"}
      - {say: "If your flat-pack box won't fit in the car, you'll have to come back, so fold the back seats down flat before you queue.", problem: "flat-pack box won't fit in the car", cause: "you'll have to come back", solution: "fold the back seats down flat before you queue"}
