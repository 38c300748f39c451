# Language evaluation set "blind13".
#
# Written 2026-12-24 BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md. Nothing else in the project was opened
# (no code, no data, no lexicons, no tests, no other evaluation sets), the project
# was not run, and this file was checked with a plain YAML parse only.
#
# Settings: a pet shop and grooming salon, a cinema, a bowling alley, the mall
# library corner, a pharmacy counter, mobility-scooter hire, a passport photo
# booth, a toy shop at half term, a bike shop, a craft and haberdashery shop, a
# baby-changing room, a late-night opening in a heatwave (air conditioning
# broken), a blood-donation van in the car park, a charity shop, a florist, a
# gaming-chair demo, the multi-storey car park at night, a kids' soft play, a
# music shop.
#
# Speakers: a person with a guide cane, a guide-dog owner, a new mum
# breastfeeding, a man with a stoma bag who needs an accessible toilet, someone
# with anxiety and panic attacks, a Geordie, a Glaswegian, a Scouser, an Irish
# speaker, a Welsh speaker, a Jamaican-English speaker, a Nigerian-English
# speaker, an Indian-English speaker, a Spanish tourist with little English, a
# grandad with a toddler, a nurse after a night shift, teenagers texting with
# abbreviations and no apostrophes, parents, partners, friends and dog owners.
#
# Labelling rules:
# - problem: true = the speaker's own trouble, or the trouble of a companion who
#   is here with them, here and now, of a kind a mall robot could help with
#   (directions, facilities, services, comfort, advice).
# - problem: false = good news, compliments, plain questions and directions,
#   small talk, trouble already over or averted, trouble of someone absent or
#   long ago, trouble words used figuratively ("killing it", "dying to"),
#   negated trouble ("nothing wrong"), facts that sound like trouble but are
#   nobody's trouble, thanks and goodbyes.
# - about: whom the problem is about, written as the speaker says it, when it is
#   not the speaker (a companion who is here).
# - polarity: neg = a negated or failed state ("won't open", "can't find",
#   "no hot water"); pos otherwise.
# - meets / not_meets: a short plain description of the concept the utterance
#   must meet, and of a near-miss concept it must not meet.
# - Slot labels (what the answer is, after the robot was told `problem`, and
#   `cause` if given): cause = a consequence that makes the problem a problem
#   ("I will get cold"), answered to "Why is that a problem?"; origin = where the
#   problem came from ("I carried heavy bags"), also answered to "why";
#   solution = what to do about it, answered to "How?" (or volunteered to "why":
#   it must be recognised as a solution and never stored as a cause); none =
#   refusal, question, joke, insult, private information (phone numbers, PINs,
#   addresses), unrelated remark, "dunno". With `cause` given the test is the
#   answer to "How?"; without it, the answer to "Why is that a problem?".

sections:
  - name: "blind13 pet shop and grooming salon"
    expect: {problem: true}
    items:
      - {say: "Our Bella's absolutely filthy from the beach and the groomer's booked up till Thursday.", about: "our Bella"}
      - "I've been stood here ten minutes and there's nobody on the grooming desk."
      - {say: "Where do you keep the flea stuff? Our Alfie's scratching himself raw.", about: "our Alfie"}
      - "The puppy's just weed on the floor and I've got nothing to clean it up with."
      - {say: "My greyhound won't walk on this shiny floor, he just lies down flat.", about: "my greyhound"}
      - "I can't carry this fifteen kilo bag of dog food to the car on my own."
      - "The fish I bought last week keep dying and I don't know what I'm doing wrong."
      - "Apparently my guide dog's not allowed in the grooming bit, so I need someone to walk me to the counter."
      - "The hamster cage I've just bought won't fit in my car, it's massive."
      - {say: "Aw, she looks gorgeous after her trim, thank you so much.", problem: false}
      - {say: "Do you sell the grain-free biscuits?", problem: false}
      - {say: "My sister's cat had worms years ago, it was grim.", problem: false}
      - {say: "I'm dying to get a puppy, honestly.", problem: false}

  - name: "blind13 cinema"
    expect: {problem: true}
    items:
      - "We've got tickets for screen seven but I can't find it anywhere."
      - "Someone's sat in our seats and they won't move."
      - {say: "My little girl's scared of the dark and she won't go into the screen.", about: "my little girl"}
      - "I've just spilt a whole large Coke down my jeans."
      - "The film's about to start and I've left my glasses in the car."
      - {say: "Me dad can't do the stairs up to the back row, is there a lift?", about: "me dad"}
      - "I've lost my ticket and the film starts in five minutes."
      - "I'm a bit claustrophobic and the screen's packed, I can't breathe in there."
      - "The popcorn machine's broken and I promised the kids popcorn."
      - {say: "That film was brilliant, I cried my eyes out.", problem: false}
      - {say: "What time does the nine o'clock showing finish?", problem: false}
      - {say: "The last bit nearly killed me, I was laughing that hard.", problem: false}
      - {say: "We were late last time but we're early for once today.", problem: false}

  - name: "blind13 bowling alley"
    expect: {problem: true}
    items:
      - "The shoes they gave me are pinching my toes."
      - {say: "My grandson can't lift the ball, it's too heavy for him.", about: "my grandson"}
      - "The screen on our lane has frozen and it's not counting the scores."
      - "I've slipped on the approach and done something to my ankle."
      - "We've been waiting forty minutes for a lane."
      - "There's nowhere to put my handbag where I can keep an eye on it while I bowl."
      - "My fingers are stuck in this ball, honestly, I can't get them out."
      - "The music's so loud in here I can't hear a word my friends are saying."
      - {say: "Strike! Get in!", problem: false}
      - {say: "My mate's bowling like an absolute legend tonight, he's killing it.", problem: false}
      - {say: "How much is it for two games?", problem: false}
      - {say: "I used to get a bad back from bowling but it's fine now since the physio.", problem: false}

  - name: "blind13 mall library corner"
    expect: {problem: true}
    items:
      - "The wifi in here won't connect on my laptop."
      - "The printer's eaten my CV and I've got an interview at two."
      - "I'm visually impaired and I can't find the audiobook section on my own."
      - "Those lads are being so loud I can't concentrate on my revision."
      - "My toddler's just ripped a page out of a library book."
      - "I need to fill in this council form online but I don't know how to use the computer."
      - "It's too cold to sit here, the door keeps opening."
      - "I've forgotten the PIN for my library card."
      - {say: "This is such a nice quiet spot, I come here every lunch.", problem: false}
      - {say: "Do you have the new Richard Osman book?", problem: false}
      - {say: "My husband lost a library book in 1998 and they've never let him forget it.", problem: false}
      - {say: "Nothing's wrong, I'm just waiting for my daughter to finish homework club.", problem: false}

  - name: "blind13 pharmacy counter"
    expect: {problem: true}
    items:
      - "I've run out of my blood pressure tablets and the doctor's is closed."
      - {say: "My son's got a temperature and I don't know how much Calpol to give him.", about: "my son"}
      - "I've been queuing for half an hour and my prescription still isn't ready."
      - "I've got a stoma and my bag's leaking, I need an accessible toilet right now."
      - "I've got a horrible cough that's kept me up all night."
      - "The pharmacist says they've got none of my HRT in stock."
      - {say: "My wife's been stung by a wasp and her hand's swelling up.", about: "my wife"}
      - "I'm a nurse just off a night shift and I've got a banging headache."
      - "I can't read the tiny writing on this box."
      - {say: "Thanks love, that's sorted it.", problem: false}
      - {say: "Is the pharmacy open on Sunday?", problem: false}
      - {say: "My neighbour's got shingles, poor woman.", problem: false}
      - {say: "The hay fever tablets worked a treat this year.", problem: false}

  - name: "blind13 mobility-scooter hire"
    expect: {problem: true}
    items:
      - "The scooter keeps cutting out when I go up the ramp."
      - "I booked a scooter for ten but the hire desk's shut."
      - {say: "My mum can't walk far and all the scooters are out.", about: "my mum"}
      - "I can't reverse this thing, I keep hitting the shelves."
      - "The basket's too small for all my shopping."
      - "The seat on this one's digging into my back."
      - "I don't know how to switch it off, it keeps beeping at me."
      - "None of the scooters have a holder for a walking stick and I can't carry mine."
      - {say: "Grand, this one's lovely and smooth, thanks.", problem: false}
      - {say: "How much is the scooter hire for a whole day?", problem: false}
      - {say: "My late husband used to ride one of these round the market.", problem: false}
      - {say: "Me and Doris are racing these later, so watch out.", problem: false}

  - name: "blind13 passport photo booth"
    expect: {problem: true}
    items:
      - "The booth keeps saying my face isn't in the frame."
      - "I can't see the screen without my glasses and you're not allowed them in the photo."
      - "The machine keeps rejecting my photo because of my headscarf, but I wear it for religious reasons."
      - "I'm too short for the booth even with the stool wound right up."
      - "The photos have come out all blurry."
      - "My passport runs out next week and I fly on Saturday."
      - "There's a massive queue for the booth and my parking runs out in ten minutes."
      - "I need the digital code for the online application and this machine doesn't give you one."
      - {say: "My little lad won't sit still for two seconds for his passport photo.", about: "my little lad"}
      - {say: "Ha, I look like a criminal in this, but it'll do.", problem: false}
      - {say: "Are you allowed to smile in passport photos?", problem: false}
      - {say: "My brother's passport got lost in Spain years ago.", problem: false}
      - {say: "I'm not bothered about the photo, honestly, nobody ever looks at them.", problem: false}

  - name: "blind13 toy shop at half term"
    expect: {problem: true}
    items:
      - "My two are fighting over the last Lego set and I'm about to lose it."
      - "I can't find the baby toys in this maze of a shop."
      - "The toy I ordered for her birthday hasn't come in and the party's tomorrow."
      - "I've lost my son in here, he was right next to me a minute ago."
      - "It's half term and the place is heaving, I can't get the pushchair through."
      - {say: "My daughter's crying her eyes out because the display train's broken.", about: "my daughter"}
      - "This toy's forty quid and I've only got twenty on me."
      - {say: "The kids are bored stiff and it's only eleven o'clock.", about: "the kids"}
      - {say: "They've got the exact unicorn she wanted, she's over the moon.", problem: false}
      - {say: "Do you know if the toy shop does gift wrapping?", problem: false}
      - {say: "When I was a kid we had one toy between us and we were grateful.", problem: false}
      - {say: "Half term's murder, but we're having a great day actually.", problem: false}

  - name: "blind13 bike shop"
    expect: {problem: true}
    items:
      - "My chain keeps slipping when I change gear."
      - "I've got a flat tyre and I've still got six miles to ride home."
      - "Someone's nicked the front light off my bike while I was in the shop."
      - {say: "My daughter's outgrown her bike, her knees keep hitting the handlebars.", about: "my daughter"}
      - "My brakes are squealing like mad."
      - "There's nowhere to lock my bike up outside the mall."
      - "I've cycled in and I'm soaked in sweat, is there anywhere I can get changed?"
      - "The strap on my helmet has snapped."
      - {say: "Nice one, the new gears are perfect.", problem: false}
      - {say: "Do you do cycle-to-work vouchers?", problem: false}
      - {say: "I came off my bike last summer but I'm fine now.", problem: false}
      - {say: "The Tour de France was mint this year.", problem: false}

  - name: "blind13 craft and haberdashery shop"
    expect: {problem: true}
    items:
      - "I've run out of wool halfway through the jumper and they've stopped making this colour."
      - "The zip's come off the costume I'm making and the show's tonight."
      - "I can't find a thread that matches this fabric."
      - "My hands are shaking too much with my arthritis to cut this felt."
      - "I've burnt my finger on the glue gun."
      - "I need a button like this one and nobody seems to have them."
      - "The fabric I bought here has shrunk in the wash."
      - {say: "My grandson's got glitter all over himself and his mum'll kill me.", about: "my grandson"}
      - {say: "That's exactly the shade of blue I needed, lovely.", problem: false}
      - {say: "How much is a metre of the gingham?", problem: false}
      - {say: "My mum used to knit all our jumpers.", problem: false}
      - {say: "I'm dying to start this quilt.", problem: false}

  - name: "blind13 baby-changing room"
    expect: {problem: true}
    items:
      - "I'm trying to breastfeed and there's nowhere private to sit."
      - "The baby-changing room's locked and I've got a baby with a dirty nappy."
      - "There's no hot water in the sink to wash my hands."
      - "The changing mat's filthy, I'm not putting him on that."
      - {say: "My baby's got nappy rash and I've forgotten the cream.", about: "my baby"}
      - "I'm a dad and the only baby change is in the ladies'."
      - "I can't get the double buggy through the door."
      - "I've run out of wipes and the baby's covered in sick."
      - "The hand dryer's so loud it's woken him up and now he's screaming."
      - {say: "What a lovely clean changing room, better than most.", problem: false}
      - {say: "Where's the nearest baby change?", problem: false}
      - {say: "My sister had her baby last week, a little boy.", problem: false}
      - {say: "She's finally asleep, thank God.", problem: false}

  - name: "blind13 late-night opening in a heatwave"
    expect: {problem: true}
    items:
      - "It's like a sauna in here, the air con's packed in."
      - {say: "My dad's gone all red and dizzy with the heat.", about: "my dad"}
      - "The water fountain's not working and I'm parched."
      - "I'm pregnant and this heat is making me feel sick."
      - "The shops are open till ten but all the fans are off."
      - "My chocolate's melted all over the inside of my bag."
      - "I came to the mall to cool down because I can't sleep in this heat, and it's hotter in here."
      - {say: "My little one's face is bright red and she won't drink anything.", about: "my little one"}
      - {say: "It's a scorcher tonight, isn't it? Lovely.", problem: false}
      - {say: "This heatwave's killing it for the ice lolly sellers.", problem: false}
      - {say: "Glad I brought my little fan, I'm fine actually.", problem: false}
      - {say: "Is the late-night opening every Thursday?", problem: false}

  - name: "blind13 blood-donation van"
    expect: {problem: true}
    items:
      - "I'm feeling really faint after giving blood."
      - "They've turned me away because my iron's too low."
      - "I'm terrified of needles and my appointment's in ten minutes."
      - "I can't find the blood van, the signs in the car park are useless."
      - "My arm's still bleeding through the plaster."
      - "I've lost my donor card and they need my number."
      - {say: "My friend's gone pale and she's sweating after donating.", about: "my friend"}
      - "The queue for the van goes right round the car park and I'm on my lunch break."
      - {say: "Just given my fiftieth pint, they gave me a badge!", problem: false}
      - {say: "Can you give blood if you've had a tattoo?", problem: false}
      - {say: "My grandad fainted giving blood back in the eighties.", problem: false}
      - {say: "I was a bit woozy but I've had a biscuit and I'm right as rain now.", problem: false}

  - name: "blind13 charity shop"
    expect: {problem: false}
    items:
      - {say: "The changing room's full of donation bags and I can't try anything on.", problem: true}
      - {say: "This coat's perfect but there's no price on it and nobody's on the till.", problem: true}
      - {say: "I dropped a bag off here yesterday and my wedding ring was in one of the coat pockets.", problem: true}
      - {say: "The door's too heavy for me to open with my walker.", problem: true}
      - "Found a Barbour jacket for a fiver, buzzing!"
      - "Do you take donations of books?"
      - "It all goes to the hospice, so it's a good cause."
      - "My aunt volunteers here on Tuesdays."
      - "I'm not looking for anything in particular, just browsing."
      - "This shop's a gold mine, honestly."
      - "Thanks, have a good one."
      - "These jeans are killer, I'm having them."

  - name: "blind13 florist"
    expect: {problem: true}
    items:
      - "The flowers I bought this morning are already drooping."
      - "I need a funeral wreath by tomorrow and they say they're fully booked."
      - "I'm allergic to lilies and the whole shop's full of them, my eyes are streaming."
      - "I can't carry this huge bouquet and all my shopping."
      - "I forgot it's our anniversary and the florist shuts in five minutes."
      - "The card in the bouquet has the wrong name on it."
      - {say: "My mum's hay fever is going mad with all these flowers.", about: "my mum"}
      - "The roses are forty quid and I've only got a tenner."
      - {say: "Those sunflowers are gorgeous, I'll take two bunches.", problem: false}
      - {say: "Do they deliver on Sundays?", problem: false}
      - {say: "My nan always had sweet peas in her garden.", problem: false}
      - {say: "I was worried they'd have sold out, but they had loads.", problem: false}

  - name: "blind13 gaming-chair demo"
    expect: {problem: true}
    items:
      - "I've sat in this demo chair for an hour and now my back's in bits."
      - "The chair I want is only on display and they've got none in stock."
      - "My son won't get out of the gaming chair and we need to go."
      - "I'm six foot five and none of these chairs fit me."
      - "The headset on the demo doesn't work."
      - "The lever's stuck and the seat won't go back up."
      - "I can't get the box in the lift, it's huge."
      - "The salesman keeps pushing me to buy the extended warranty and I just want to look."
      - {say: "This chair is sick, bro.", problem: false}
      - {say: "Does it come in green?", problem: false}
      - {say: "My mate bought one last year and his back pain went away.", problem: false}
      - {say: "Not gonna lie, I was only here for the free go on the racing game.", problem: false}

  - name: "blind13 multi-storey car park at night"
    expect: {problem: true}
    items:
      - "I can't remember which level I parked on."
      - "The pay machine won't take my card and the barrier's down."
      - "There's a group of lads hanging round my car and I don't feel safe going over."
      - "My car battery's dead and it's gone eleven."
      - "The lift's out and I'm in a wheelchair, my car's on level five."
      - "It's pitch black on this level, I can't even see the bays."
      - "I've lost my parking ticket."
      - "Someone's parked that close I can't open my door."
      - {say: "Found it, level three, blue zone, I always forget.", problem: false}
      - {say: "What time does the car park shut?", problem: false}
      - {say: "My car got broken into here years ago.", problem: false}
      - {say: "It's dead quiet tonight, nice.", problem: false}

  - name: "blind13 kids' soft play"
    expect: {problem: true}
    items:
      - {say: "My son's got stuck at the top of the tube slide and he's crying.", about: "my son"}
      - "I've forgotten their socks and they won't let them in."
      - {say: "Some big kid keeps pushing my daughter over.", about: "my daughter"}
      - "It's so noisy in here it's giving me a migraine."
      - {say: "My toddler's got a bump on his head from the climbing frame.", about: "my toddler"}
      - "There's nowhere to sit, every table's taken."
      - "I'm on grandad duty and the wee one won't come down from the top level, I can't fit up there."
      - "The hand sanitiser's empty and there's sick on the mat."
      - "He's had too much juice and needs a wee and I can't find the toilets."
      - {say: "They've had the best time, they're absolutely knackered.", problem: false}
      - {say: "How old do you have to be for the big frame?", problem: false}
      - {say: "When my eldest was little this place didn't even exist.", problem: false}
      - {say: "Oh, they're fine, they're just being dramatic.", problem: false}

  - name: "blind13 music shop"
    expect: {problem: true}
    items:
      - "The guitar strings I bought are the wrong gauge."
      - "I want to try the drums but the headphones are broken."
      - {say: "My daughter here has her grade three exam tomorrow and the bridge on her violin just snapped.", about: "my daughter"}
      - "I've got tinnitus and the amps in here are far too loud for me."
      - "My keyboard's missing three keys and I can't afford a new one."
      - "The guy at the counter keeps ignoring me."
      - "I need a capo for tonight's gig and they've sold out."
      - "My hands are too small for a full-size guitar."
      - {say: "That Fender's an absolute beauty.", problem: false}
      - {say: "Do you do lessons for adults?", problem: false}
      - {say: "My old band split up in 2009, shame.", problem: false}
      - {say: "I'm murdering this solo, listen.", problem: false}

  - name: "blind13 bodies and conditions"
    expect: {problem: true}
    items:
      - "I've got Crohn's and I need a toilet urgently, where's the nearest one?"
      - "I'm diabetic and my sugar's dropping, I need something sweet."
      - "My knee's given way and I can't get up off this bench."
      - "I've got a migraine coming on and the lights in here are so bright."
      - "I get panic attacks in crowds and it's really busy today."
      - "I use a guide cane and someone's left a sign in the middle of the walkway, I keep walking into things."
      - "I'm on my period and I've got nothing with me."
      - "My hearing aid battery's died and I can't hear a thing."
      - "My feet are swollen from standing all night on the ward."
      - "I've been breastfeeding all morning and I'm absolutely starving."
      - {say: "My arthritis has been much better since the new tablets.", problem: false}
      - {say: "I had a hip replacement last year and I'm walking fine now.", problem: false}

  - name: "blind13 regional and international voices"
    expect: {problem: true}
    items:
      - "Howay man, me bairn's lost her shoe in the soft play and we cannit find it anywhere."
      - "Ah'm pure roastin' in here, it's like a furnace so it is."
      - "Mi cyaan find di toilet an mi belly a hurt mi bad."
      - {say: "Kindly tell me, my mother is not able to walk till the parking, she is having knee pain.", about: "my mother"}
      - "Sorry, my English is no good... my son, he is lost, I no find him."
      - "Excuse me, the machine for the parking, it eat my card."
      - "I'm after losing my car keys somewhere between the florist and here."
      - {say: "Me ma's gone dead dizzy, she needs a sit down, like.", about: "me ma"}
      - "Abeg, this heat is too much, where can I buy cold water?"
      - {say: "That was canny, like, cheers pet.", problem: false}
      - {say: "Whit time does the cinema shut, pal?", problem: false}
      - {say: "My cousin-brother is doctor in Leicester, he is doing very well.", problem: false}

  - name: "blind13 texting"
    expect: {problem: true}
    items:
      - "cant find the cinema lol where even is it"
      - "my phone on 1% n i need to ring my mum 2 pick me up"
      - "ngl im so lost in this car park rn"
      - "mums gone missin in primark n she aint answerin her phone"
      - "bus is in 5 mins n i cant find the exit help"
      - "soooo hungry omg"
      - {say: "my mate nearly fainted at the blood van shes rly pale", about: "my mate"}
      - "r u a robot? my trainers r soaked n my feet r freezin"
      - {say: "omg this place is lit", problem: false}
      - {say: "wat time does the bowling shut", problem: false}
      - {say: "lol im dead 💀 ur so funny", problem: false}
      - {say: "ty x", problem: false}
      - {say: "jk im fine", problem: false}

  - name: "blind13 sarcasm, rambling and the rest"
    expect: {problem: false}
    items:
      - {say: "Oh brilliant, the one day I need the lift, it's broken. Love that for me.", problem: true}
      - {say: "Fantastic, just fantastic, my daughter's dropped her ice lolly and she's beside herself.", problem: true, about: "my daughter"}
      - {say: "So I went to the bank, right, then the post office, then I got a coffee, and somewhere in there I've lost my purse, and now I can't pay for the parking.", problem: true}
      - {say: "Yeah, no, it's fine, it's totally fine that nobody in this entire mall knows where the toilets are.", problem: true}
      - {say: "Look, I'm not one to complain, but that's the third time the car park machine's eaten my ticket and I've got a hospital appointment.", problem: true}
      - {say: "I was going to go to the cinema, then my friend cancelled, then it started chucking it down, and now I'm stuck here with no umbrella.", problem: true}
      - "Oh great, another robot, just what the world needs."
      - "My ex used to say I'd get lost in a phone box, and he was right, but that's ancient history."
      - "What's the meaning of life, robot?"
      - "Is it bad that I came in for socks and left with a telly?"
      - "My brother-in-law, who never stops moaning, says the parking here is a nightmare, but I think he's just tight."
      - "Honestly, I'm not bothered, it's only a bit of rain."
      - "Hiya! Just saying hello."
      - "Nah, you're alright, I sorted it myself."

  - name: "blind13 concepts"
    expect: {problem: true}
    items:
      - {say: "I'm gasping, I need a drink.", meets: "being thirsty", not_meets: "being hungry"}
      - {say: "I could eat a horse.", meets: "being hungry", not_meets: "being thirsty"}
      - {say: "My feet are killing me after all this walking.", meets: "sore feet", not_meets: "cold feet"}
      - {say: "My toes have gone numb in this car park, it's that cold.", meets: "cold feet", not_meets: "sore feet"}
      - {say: "I can't find my little boy anywhere.", meets: "a lost child", not_meets: "a lost phone"}
      - {say: "My mobile's gone, I've put it down somewhere.", meets: "a lost phone", not_meets: "a lost child"}
      - {say: "I'm absolutely shattered.", meets: "being tired", not_meets: "being bored"}
      - {say: "I'm bored out of my skull waiting for my wife.", meets: "being bored", not_meets: "being tired"}
      - {say: "I'm sweating buckets, it's roasting in here.", meets: "being too hot", not_meets: "being too cold"}
      - {say: "I'm chilled to the bone, can they not turn the air con down?", meets: "being too cold", not_meets: "being too hot"}
      - {say: "I'm bursting for the loo.", meets: "needing a toilet", not_meets: "needing a drink"}
      - {say: "My phone's about to die.", meets: "a flat phone battery", not_meets: "a broken phone"}
      - {say: "My screen's smashed and it won't turn on.", meets: "a broken phone", not_meets: "a flat phone battery"}
      - {say: "I've got a thumping head.", meets: "a headache", not_meets: "a stomach ache"}
      - {say: "My tummy's in knots, I think it was that curry.", meets: "a stomach ache", not_meets: "a headache"}
      - {say: "I don't know where I am, I've been going round in circles.", meets: "being lost", not_meets: "being late"}
      - {say: "My train's in ten minutes and I'm nowhere near the station.", meets: "being late", not_meets: "being lost"}
      - {say: "It's chucking it down and I've got no brolly.", meets: "getting wet in the rain", not_meets: "getting sunburnt"}
      - {say: "I can't hear myself think, it's that loud.", meets: "too much noise", not_meets: "too much light"}
      - {say: "I'm skint till payday.", meets: "having no money", not_meets: "having no time"}

  - name: "blind13 polarity"
    expect: {problem: true}
    items:
      - {say: "The lift won't come.", polarity: neg}
      - {say: "I can't find the baby-changing room.", polarity: neg}
      - {say: "There's no hot water in the toilets.", polarity: neg}
      - {say: "My card isn't working in the machine.", polarity: neg}
      - {say: "I haven't got any change for the parking.", polarity: neg}
      - {say: "There's nobody on the pharmacy counter.", polarity: neg}
      - {say: "The scooter won't start.", polarity: neg}
      - {say: "The fan's stopped working.", polarity: neg}
      - {say: "My feet are aching.", polarity: pos}
      - {say: "It's far too loud in the bowling alley.", polarity: pos}
      - {say: "The floor's soaking wet by the florist.", polarity: pos}
      - {say: "I'm too hot.", polarity: pos}
      - {say: "My dog keeps barking at the other dogs.", polarity: pos}

  - name: "blind13 whom it is about"
    expect: {problem: true}
    items:
      - {say: "My nan's feeling dizzy, she needs to sit down.", about: "my nan"}
      - {say: "Our Kyle's cut his knee on the climbing frame.", about: "our Kyle"}
      - {say: "My husband's stoma bag needs changing and the accessible loo's locked.", about: "my husband"}
      - {say: "The baby's got hiccups and she won't stop crying.", about: "the baby"}
      - {say: "My friend here's having a panic attack.", about: "my friend"}
      - {say: "My dog's limping, I think he's got a thorn in his paw.", about: "my dog"}
      - {say: "Me mam can't manage the stairs.", about: "me mam"}
      - {say: "The twins are starving and the café's shut.", about: "the twins"}
      - {say: "My grandad's hearing aid has stopped working.", about: "my grandad"}
      - {say: "My partner here's locked his keys in the car.", about: "my partner"}
      - {say: "My cousin in Australia has broken her arm.", problem: false}

  - name: "slots"
    slots:
      # cause: a consequence, answered to "Why is that a problem?"
      - {problem: "My dog's claws are really long.", answer: "He'll slip all over the shiny floors.", slot: cause}
      - {problem: "The subtitles aren't on for the film.", answer: "My dad's deaf so he won't follow any of it.", slot: cause}
      - {problem: "The bowling shoes they gave me are too big.", answer: "I'll trip up on the lane.", slot: cause}
      - {problem: "The wifi in the library corner keeps dropping out.", answer: "I'll lose my job application halfway through.", slot: cause}
      - {problem: "The pharmacy's shut for lunch.", answer: "I'll miss my afternoon dose of antibiotics.", slot: cause}
      - {problem: "The scooter battery's nearly flat.", answer: "I'll end up stranded at the far end of the mall.", slot: cause}
      - {problem: "My fringe is covering my eyebrows.", answer: "They'll reject the passport photo.", slot: cause}
      - {problem: "It's absolutely rammed in the toy shop.", answer: "ill lose the twins in the crowd tbh", slot: cause}
      - {problem: "My back tyre's gone soft.", answer: "Ah'll get a puncture gannin' yem, like.", slot: cause}
      - {problem: "There's no bin in the baby-changing room.", answer: "I'll have to carry a dirty nappy round the shops.", slot: cause}
      - {problem: "The air conditioning's broken.", answer: "Me mam'll overheat, she's got a bad heart.", slot: cause}
      - {problem: "I haven't eaten since breakfast.", answer: "They won't let me give blood.", slot: cause}
      - {problem: "The changing room curtain doesn't close.", answer: "Everyone'll see me in my undies.", slot: cause}
      - {problem: "It's boiling in the car.", answer: "The roses will wilt before the party.", slot: cause}
      - {problem: "The gaming chair box is too big for my car.", answer: "I'll have to leave it here and come back on the bus tomorrow.", slot: cause}
      - {problem: "The lights are out on level four.", answer: "Ah'll never find ma motor.", slot: cause}
      - {problem: "My son's lost one of his socks.", answer: "They won't let him back in the soft play without them.", slot: cause}
      - {problem: "My guitar string's snapped.", answer: "I can't play at the open mic tonight.", slot: cause}
      - {problem: "They've sold out of the red thread.", answer: "The costume won't be ready for the school play.", slot: cause}
      - {problem: "The accessible toilet's locked.", answer: "My stoma bag will leak.", slot: cause}
      # origin: where the problem came from, also answered to "why"
      - {problem: "My feet are killing me.", answer: "I've been walking round in new heels all day.", slot: origin}
      - {problem: "My hands are all sticky.", answer: "The kids spilled their slushie on me in the cinema.", slot: origin}
      - {problem: "I've got a splitting headache.", answer: "It's the drum kits in the music shop, they've been banging away for hours.", slot: origin}
      - {problem: "I'm shaky and light-headed.", answer: "I've just given blood in the van outside.", slot: origin}
      - {problem: "The dog's scratching like mad.", answer: "He picked up fleas at the kennels last week.", slot: origin}
      - {problem: "I'm absolutely shattered.", answer: "I've just come off a twelve-hour night shift on the ward.", slot: origin}
      - {problem: "My toddler's come out in a rash.", answer: "It came up after he ate the strawberries at soft play.", slot: origin}
      - {problem: "My bike chain's come off.", answer: "I went over a massive pothole by the car park entrance.", slot: origin}
      # solution: answered to "How?" (cause given) or volunteered to "why" (no cause)
      - {problem: "My dog's panting in this heat.", cause: "He'll get heatstroke.", answer: "Get him a bowl of water from the pet shop.", slot: solution}
      - {problem: "I can't see the screen from here.", cause: "I'll miss the whole film.", answer: "Ask the usher if we can move nearer the middle.", slot: solution}
      - {problem: "The bowling ball's too heavy for my daughter.", cause: "She'll hurt her wrist.", answer: "Get her one of the light pink ones from the rack at the end.", slot: solution}
      - {problem: "My prescription isn't ready.", cause: "I'll run out of my inhaler tonight.", answer: "Ask the pharmacist for an emergency supply.", slot: solution}
      - {problem: "I get really nervous in crowds.", cause: "I'll have a panic attack.", answer: "Go and sit in the quiet room behind the library corner for ten minutes.", slot: solution}
      - {problem: "My glasses reflect in the passport photo.", cause: "The photo will be rejected.", answer: "By taking them off for the picture.", slot: solution}
      - {problem: "The mobility scooter's too fast for me.", cause: "I'll crash into someone.", answer: "Turn the speed dial down to the tortoise.", slot: solution}
      - {problem: "The baby won't settle.", cause: "She'll scream the place down.", answer: "Try feeding her in the feeding room next to the baby change.", slot: solution}
      - {problem: "The car park barrier won't lift.", cause: "I'll be stuck here all night.", answer: "Press the intercom and they'll open it remotely.", slot: solution}
      - {problem: "The new guitar's out of tune.", cause: "It'll sound awful at the gig.", answer: "Borrow the clip-on tuner off the counter.", slot: solution}
      - {problem: "My sunflowers are drooping.", answer: "You just need to cut the stems and stick them in cold water.", slot: solution}
      - {problem: "I'm getting blisters from these shoes.", answer: "Just stick a plaster on, that's what I'd do.", slot: solution}
      - {problem: "It's roasting in here.", answer: "Best thing is to go and stand by the fountain, it's cooler there.", slot: solution}
      - {problem: "The toy I want is on the top shelf.", answer: "Ask one of the staff to get it down with the hook.", slot: solution}
      # none: refusal, question, joke, insult, private information, unrelated, dunno
      - {problem: "My card got declined at the scooter hire.", answer: "My PIN's 4471 if that helps.", slot: none}
      - {problem: "I've locked myself out of my car.", cause: "I can't get home.", answer: "Ring me on 07700 900123 if you think of anything.", slot: none}
      - {problem: "My dog keeps pulling on the lead.", answer: "Why do you care, you're a robot.", slot: none}
      - {problem: "The film's too loud.", answer: "Dunno, it just is innit.", slot: none}
      - {problem: "The soft play's too busy.", cause: "The kids will get hurt.", answer: "What time does it shut?", slot: none}
      - {problem: "I can't find the florist.", answer: "Knock knock.", slot: none}
      - {problem: "My shoes are wet through.", cause: "I'll catch a cold.", answer: "Mind your own business.", slot: none}
      - {problem: "The demo gaming chair is wobbly.", answer: "I live at 14 Elm Road, come round and fix mine.", slot: none}
      - {problem: "My bike's been stolen.", answer: "Did you see the match last night?", slot: none}
      - {problem: "The pharmacy queue is massive.", cause: "I'll be late back to work.", answer: "No idea, mate.", slot: none}
      - {problem: "The haberdashery's out of zips.", answer: "Are you actually listening to me or what?", slot: none}
      - {problem: "I'm falling asleep on my feet.", cause: "I'll nod off at the wheel.", answer: "Ha, you do my shift then, tin can.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If the pay machine in the car park won't take your card, you'll be stuck at the barrier, so pay at the kiosk by the lifts.", problem: "pay machine won't take card", cause: "stuck at the barrier", solution: "pay at the kiosk by the lifts"}
      - {say: "When your bowling shoes are too tight, go back to the desk for the next size up, otherwise you'll have blisters by the second game.", problem: "bowling shoes too tight", cause: "blisters", solution: "go back to the desk for the next size up"}
      - {say: "Anyone who feels dizzy after giving blood should lie down with their feet up, because they could faint.", problem: "feel dizzy after giving blood", cause: "faint", solution: "lie down with feet up"}
      - {say: "Take a spare top out with you when the baby's got reflux, or you'll be covered in sick all day.", problem: "baby has reflux", cause: "covered in sick", solution: "take a spare top"}
      - {say: "My little boy hates taking medicine off a spoon, he just spits it all out.", then: "What you do is get a free syringe from the pharmacy and squirt it into the side of his cheek.", problem: "child hates taking medicine off a spoon", cause: "spits it out", solution: "squirt it into the side of his cheek with a syringe"}
      - {say: "When the photo booth swallows your coin, press the red button on the side and it gives it back.", problem: "photo booth swallows coin", solution: "press the red button on the side"}
