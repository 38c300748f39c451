# Language evaluation set "blind22".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md. No code, data, lexicons, tests, other evaluation sets,
# READMEs or git history were read, and the system was not run. Every utterance was written as
# people talk, not from any word list. It is Christmas Eve in the mall.
# Settings: noodle bar, churros cart, fancy dress costume shop, model railway display, silent disco
#   in the atrium, go-kart track, inflatable obstacle course, karaoke booth, whisky and gin tasting
#   stall, sewing-machine shop, tyre-fitting garage in the car park, newsagent and lottery kiosk,
#   mall shuttle bus to the park-and-ride, smokers' shelter outside the entrance, drinking fountain,
#   mall creche, hotel reception attached to the mall, Christmas lights switch-on crowd,
#   a wreath-making class.
# Speakers: Glaswegian, Brummie, Geordie, Polish, Spanish, Brazilian Portuguese, mainland Chinese and
#   Japanese learners of English, Pakistani English, a deaf person who types short sentences, a teen
#   in text speak, a mum with a newborn, a blind man with a guide dog, a farmer up for the day,
#   a bride-to-be on her hen day.
# Mixed in: typos, missing apostrophes, text speak, hedges, rambling, politeness, sarcasm,
#   companions' troubles, two troubles in one sentence, Christmas Eve shopping mood.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with them,
#                    here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words, negated trouble ("nothing wrong"), facts nobody is troubled by,
#                    thanks and goodbyes.
#   about: whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working), pos
#                    otherwise; only where clear.
#   meets = a plain concept the utterance's problem is an instance of (said plainly, e.g. "I am cold",
#           "my feet hurt", "the lift is broken"); not_meets = a near miss it must not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence, origin = where it
#          came from, none = refusal/joke/insult/private info/unrelated/dunno/question. With a cause
#          given, the answer to "How can it be solved?": solution = a fix, none = as above (and
#          harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.
sections:
  - name: "blind22 noodle bar"
    expect: {problem: true}
    items:
      - {say: "These chopsticks are useless, the noodles keep sliding straight back into the bowl.", polarity: pos}
      - {say: "Och, this ramen's that spicy ma mouth's on fire, so it is.", polarity: pos}
      - {say: "The card machine at the noodle counter wont take my card, it just beeps at me.", polarity: neg}
      - {say: "My wee boy's knocked his broth all down his Christmas jumper.", about: "my wee boy", polarity: pos}
      - {say: "Excuse me, I am allergy to peanut and I think this sauce have peanut inside.", polarity: pos}
      - {say: "I've been waiting forty minutes and my buzzer still hasn't gone off.", polarity: neg}
      - {say: "There's not one free seat in here and I'm stood holding a tray of hot soup."}
      - {say: "My husband's burnt his tongue on the dumplings, he can barely talk, bless him.", about: "my husband", polarity: pos}
      - {say: "Is the noodle bar open on Boxing Day, do you know?", problem: false}
      - {say: "Best katsu curry I've had all year, honestly, tell the chef.", problem: false}
      - {say: "I nearly dropped my whole bowl but I caught it just in time, ha.", problem: false}
      - {say: "My nan used to scald her mouth on soup every single Christmas when I was little.", problem: false}

  - name: "blind22 churros cart"
    expect: {problem: true}
    items:
      - {say: "These churros are stone cold, they must've been sat there since lunchtime.", polarity: pos}
      - {say: "I've got chocolate sauce all over my hands and there's no napkins anywhere.", polarity: pos}
      - {say: "Ay, the queue is very long and my bus is leaving in ten minutes.", polarity: pos}
      - {say: "Wor lass has dropped her churros on the floor and she's bubbling her eyes out, man.", about: "wor lass", polarity: pos}
      - {say: "The cart only takes cash and I haven't got a penny on me.", polarity: neg}
      - {say: "Sugar's gone right in my eye, it really stings.", polarity: pos}
      - {say: "i rly want churros but ive only got 2 quid n they r 4 lol"}
      - {say: "Sorry to bother you, the man says they've run out of dipping sauce but I've already paid for it."}
      - {say: "How much is a bag of six churros?", problem: false}
      - {say: "Mmm, these are proper crispy, gorgeous they are.", problem: false}
      - {say: "Thank you ever so much, you're a star.", problem: false}
      - {say: "That churros cart is killing it this Christmas, everyone's queuing.", problem: false}

  - name: "blind22 fancy dress costume shop"
    expect: {problem: true}
    items:
      - {say: "The zip on this elf costume's jammed and I can't get out of it.", polarity: neg}
      - {say: "Bride-to-be here! My veil's ripped right down the middle and the hen do starts at two!", polarity: pos}
      - {say: "They haven't got a Santa suit in extra large anywhere in the shop.", polarity: neg}
      - {say: "My mate's wig keeps falling over his eyes, he can't see a thing.", about: "my mate"}
      - {say: "This reindeer onesie is so itchy I'm scratching like a dog with fleas.", polarity: pos}
      - {say: "The changing room's locked and there's no staff about to open it."}
      - {say: "Is very small this costume, I cannot close the buttons on belly.", polarity: neg}
      - {say: "My face paint's running down my neck cos I'm roasting in here.", polarity: pos}
      - {say: "Do you sell pirate hats for kids?", problem: false}
      - {say: "My brother had a total costume disaster at his stag do years ago, he still won't talk about it.", problem: false}
      - {say: "I look amazing in this tinsel boa, don't I?", problem: false}
      - {say: "There's nothing wrong with the costume, I just fancied a natter.", problem: false}

  - name: "blind22 model railway display"
    expect: {problem: true}
    items:
      - {say: "My little lad can't see the trains over all the grown-ups.", about: "my little lad", polarity: neg}
      - {say: "My little girl's dropped her glove over the barrier onto the layout and we can't reach it.", about: "my little girl"}
      - {say: "I am deaf. Cannot hear the announcement. What did it say?", polarity: neg}
      - {say: "Grr, the bloke in front's rucksack keeps bashing me in the face.", polarity: pos}
      - {say: "Ive lost my reading glasses somewhere round the railway stand.", polarity: pos}
      - {say: "My grandad's been stood watching for two hours and his legs are giving up on him.", about: "my grandad", polarity: pos}
      - {say: "The lights over the layout keep flickering and it's giving me a right headache.", polarity: pos}
      - {say: "My toddler's got a tiny model sheep in his mouth and won't give it back.", about: "my toddler"}
      - {say: "Which gauge is that layout, do you know?", problem: false}
      - {say: "The little steam engine is wonderful, look at the smoke coming out.", problem: false}
      - {say: "The train came off the rails earlier but the chap put it back in a second.", problem: false}
      - {say: "My week's been a total train wreck, ha, but today's lovely.", problem: false}

  - name: "blind22 silent disco in the atrium"
    expect: {problem: true}
    items:
      - {say: "My headphones keep cutting out right in the middle of the songs.", polarity: pos}
      - {say: "I can't find the button to change the channel on these headphones.", polarity: neg}
      - {say: "This headset's pinching my ears something rotten.", polarity: pos}
      - {say: "bro my phone fell out my pocket while i was dancin n i cant find it anywhere", polarity: pos}
      - {say: "My friend's got a cracking headache from all the flashing lights.", about: "my friend", polarity: pos}
      - {say: "These headphones are way too loud and the volume wheel won't budge."}
      - {say: "I'm sweating buckets in this coat and there's nowhere to put it down."}
      - {say: "They've run out of headphones and my two are gutted, they've been waiting ages.", about: "my two"}
      - {say: "What time does the silent disco finish tonight?", problem: false}
      - {say: "That was dead funny, watching everyone dance to nothing!", problem: false}
      - {say: "My headphones died earlier but they swapped them straight away, no bother.", problem: false}
      - {say: "The DJ absolutely killed it, what a set.", problem: false}

  - name: "blind22 go-kart track"
    expect: {problem: true}
    items:
      - {say: "My kart keeps pulling to the left, I nearly went into the wall twice.", polarity: pos}
      - {say: "The helmet they gave me is massive, it wobbles about on my head.", polarity: pos}
      - {say: "Sumimasen, I have long hair and the hairnet, it does not fit over.", polarity: neg}
      - {say: "My son is too short for the big karts and he's heartbroken.", about: "my son", polarity: pos}
      - {say: "I stink of petrol and I'm meeting the in-laws for dinner in an hour.", polarity: pos}
      - {say: "Bashed my knee on the steering column and it's swelling up.", polarity: pos}
      - {say: "My name's not on the timing screen and I've paid for ten laps.", polarity: neg}
      - {say: "Me hands have gone all numb from the vibration, bab.", polarity: pos}
      - {say: "How old do you have to be to drive the adult karts?", problem: false}
      - {say: "Fastest lap of the day, get in!", problem: false}
      - {say: "My cousin crashed a go-kart in Tenerife once, broke his wrist.", problem: false}
      - {say: "I almost spun off at the hairpin but I held it, what a save.", problem: false}

  - name: "blind22 inflatable obstacle course"
    expect: {problem: true}
    items:
      - {say: "My daughter's stuck at the top of the big slide and she's too frightened to come down.", about: "my daughter"}
      - {say: "I've got a nasty friction burn on my elbow off that slide.", polarity: pos}
      - {say: "My socks are soaking, there's water all over the bouncy bit.", polarity: pos}
      - {say: "I've lost one of my earrings somewhere in the ball pit.", polarity: pos}
      - {say: "The whole thing's going soft and saggy, I think the blower's stopped."}
      - {say: "My little one's been flattened by the bigger kids three times now.", about: "my little one", polarity: pos}
      - {say: "I can't get up the climbing wall bit, my arms just give up.", polarity: neg}
      - {say: "Desculpa, my son he is bleeding from the nose, he hit the face on the wall.", about: "my son", polarity: pos}
      - {say: "Is there an age limit for the obstacle course?", problem: false}
      - {say: "That was brilliant, I haven't laughed that much in years.", problem: false}
      - {say: "The kids are at their dad's today so I'm just having a nosey.", problem: false}
      - {say: "No bumps, no bruises, we all came out in one piece.", problem: false}

  - name: "blind22 karaoke booth"
    expect: {problem: true}
    items:
      - {say: "The microphone's not working, nothing comes out when I sing.", polarity: neg}
      - {say: "The song list is all in Korean and I can't read a word of it.", polarity: neg}
      - {say: "My voice has gone all croaky, I can hardly get a note out.", polarity: pos}
      - {say: "The screen's frozen halfway through Last Christmas, typical.", polarity: pos}
      - {say: "Someone's spilled a full pint all over the seats in our booth.", polarity: pos}
      - {say: "One of my hens has lost her sash and her tiara in here somewhere.", about: "one of my hens", polarity: pos}
      - {say: "It's boiling in this booth and the air con isn't even on."}
      - {say: "We paid for an hour but the timer says five minutes left, we've only done two songs.", polarity: pos}
      - {say: "Have you got any Mariah Carey on this thing?", problem: false}
      - {say: "My mate absolutely murdered that song, murdered it.", problem: false}
      - {say: "We sounded awful but we had a right laugh.", problem: false}
      - {say: "Cheers for that, bye now!", problem: false}

  - name: "blind22 whisky and gin tasting stall"
    expect: {problem: true}
    items:
      - {say: "I've had a few too many wee samples and now the room's spinning.", polarity: pos}
      - {say: "My wife's had one gin too many and she's feeling sick.", about: "my wife", polarity: pos}
      - {say: "I'm driving, so I can't taste any of it and I'm bored stiff."}
      - {say: "The little tasting glasses are all sticky, nobody's washed them.", polarity: pos}
      - {say: "I need a present for my dad and I know nothing about whisky, help."}
      - {say: "The bottle I wanted for my boss is sold out."}
      - {say: "They won't serve me without ID and I left my driving licence at home.", polarity: neg}
      - {say: "That smoky one's left a horrible taste in my mouth, like a bonfire.", polarity: pos}
      - {say: "Which gin do you reckon goes best with tonic?", problem: false}
      - {say: "That Islay malt was cracking, I'm having a bottle.", problem: false}
      - {say: "My uncle used to get steaming on whisky every Hogmanay, God rest him.", problem: false}
      - {say: "I'm not drunk, I'm perfectly fine, don't you worry.", problem: false}

  - name: "blind22 sewing-machine shop"
    expect: {problem: true}
    items:
      - {say: "The needle on my machine keeps snapping every few minutes.", polarity: pos}
      - {say: "The bobbin thread keeps getting in a big tangle underneath.", polarity: pos}
      - {say: "I bought the wrong size bobbins and they won't let me swap them without the receipt."}
      - {say: "Pricked my finger on a pin and it won't stop bleeding.", polarity: neg}
      - {say: "My mum can't thread the needle, her eyes aren't what they were.", about: "my mum", polarity: neg}
      - {say: "The hem on my dress has come down and the work party's tonight.", polarity: pos}
      - {say: "The manual's only in German and I can't make head nor tail of it.", polarity: neg}
      - {say: "The machine I bought here last week makes this awful grinding noise.", polarity: pos}
      - {say: "Do you do sewing lessons for beginners?", problem: false}
      - {say: "My granny made all our clothes on an old Singer back in the sixties.", problem: false}
      - {say: "The thread snapped a minute ago but I've rethreaded it now, all good.", problem: false}
      - {say: "These fabrics are gorgeous, I could spend all day in here.", problem: false}

  - name: "blind22 tyre-fitting garage in the car park"
    expect: {problem: true}
    items:
      - {say: "I've got a flat tyre on the pickup and I need to be back for milking by five.", polarity: pos}
      - {say: "The tyre pressure warning light's come on again on my dashboard.", polarity: pos}
      - {say: "They said they can't fit my tyre till Thursday and I need the car tomorrow.", polarity: neg}
      - {say: "I've only gone and locked my keys in the car while they were doing the tyres.", polarity: pos}
      - {say: "The wheel nuts are that tight I can't shift them.", polarity: neg}
      - {say: "The waiting room's freezing and the heater's not working."}
      - {say: "My partner left the headlights on and now the battery's flat.", about: "my partner"}
      - {say: "I think I've run over a nail, the tyre's hissing like a snake.", polarity: pos}
      - {say: "How long does a tyre change usually take?", problem: false}
      - {say: "They had me done in twenty minutes, brilliant service.", problem: false}
      - {say: "My tyre was a bit low but the lad pumped it up, it's fine now.", problem: false}
      - {say: "My brother in Leeds has had four punctures this year, the roads are shocking up there.", problem: false}

  - name: "blind22 newsagent and lottery kiosk"
    expect: {problem: true}
    items:
      - {say: "The lottery machine's broken and the draw's at eight."}
      - {say: "I think I've lost my scratchcard and it was a winner!", polarity: pos}
      - {say: "They've sold out of the Christmas Radio Times already."}
      - {say: "I can't reach the magazines on the top shelf from my wheelchair.", polarity: neg}
      - {say: "The kiosk wont let me top up my phone, it keeps saying error.", polarity: neg}
      - {say: "My ticket is saying I have won but the shopkeeper is telling the machine is not allowing to pay.", polarity: neg}
      - {say: "I've got no change for the parking meter and the kiosk won't break a twenty."}
      - {say: "My mum's had her purse pinched while she was buying stamps.", about: "my mum", polarity: pos}
      - {say: "What were the EuroMillions numbers last night?", problem: false}
      - {say: "I won a tenner on a scratchcard, made my day!", problem: false}
      - {say: "Nothing's wrong, love, I'm just waiting for the wife.", problem: false}
      - {say: "The papers say the whole country's going to the dogs again.", problem: false}

  - name: "blind22 mall shuttle bus to the park-and-ride"
    expect: {problem: true}
    items:
      - {say: "The shuttle bus hasn't turned up and I've been stood here half an hour.", polarity: neg}
      - {say: "I've missed the last shuttle back to the park-and-ride.", polarity: pos}
      - {say: "I've got all these bags and there's no room for them on the bus."}
      - {say: "The driver says my guide dog isn't allowed on the shuttle.", polarity: neg}
      - {say: "The shuttle's packed and my mum can't stand up for the whole journey.", about: "my mum", polarity: neg}
      - {say: "I don't know which stop is for the blue car park.", polarity: neg}
      - {say: "Me and the baby are getting soaked at this stop, there's no shelter at all."}
      - {say: "The ticket machine at the shuttle stop has eaten my coins.", polarity: pos}
      - {say: "How often does the shuttle run on Christmas Eve?", problem: false}
      - {say: "The driver was lovely, he helped me with all my bags.", problem: false}
      - {say: "I thought I'd missed it but the bus was running late too, lucky me.", problem: false}
      - {say: "My daughter in Australia can never get a bus on time either.", problem: false}

  - name: "blind22 smokers' shelter outside the entrance"
    expect: {problem: true}
    items:
      - {say: "My lighter's run out of gas."}
      - {say: "The wind keeps blowing my lighter out, I've tried ten times.", polarity: pos}
      - {say: "The shelter's that full of smoke it's making my eyes water.", polarity: pos}
      - {say: "Dropped my last cigs in a puddle, gutted.", polarity: pos}
      - {say: "The roof's leaking and it's dripping right down the back of my neck.", polarity: pos}
      - {say: "My husband's having a coughing fit out here and he can't stop.", about: "my husband"}
      - {say: "There's no bin for the ends, they're all over the floor."}
      - {say: "I can't find the way back in, all these doors look the same.", polarity: neg}
      - {say: "Where can I buy nicotine patches round here?", problem: false}
      - {say: "I gave up five years ago, best thing I ever did.", problem: false}
      - {say: "Smoking's bad for you, everyone knows that.", problem: false}
      - {say: "Merry Christmas, mate, enjoy your night.", problem: false}

  - name: "blind22 drinking fountain"
    expect: {problem: true}
    items:
      - {say: "The drinking fountain's not working, not a drop comes out.", polarity: neg}
      - {say: "The water from the fountain tastes funny, kind of metallic.", polarity: pos}
      - {say: "I'm parched and the fountain's too high for the kids anyway."}
      - {say: "It squirts everywhere, I've soaked the front of my shirt.", polarity: pos}
      - {say: "I need to take my tablets and I've got nothing to wash them down with."}
      - {say: "My dog's panting like mad, he needs a drink, poor lad.", about: "my dog", polarity: pos}
      - {say: "The button's that stiff I can't push it down.", polarity: neg}
      - {say: "Someone's stuck chewing gum in the spout, it's disgusting.", polarity: pos}
      - {say: "Is the water in the fountain safe to drink?", problem: false}
      - {say: "Lovely cold water that, just what I needed.", problem: false}
      - {say: "I was gasping but I've had a drink now, ta.", problem: false}
      - {say: "Water, water everywhere, as they say.", problem: false}

  - name: "blind22 mall creche"
    expect: {problem: true}
    items:
      - {say: "The creche is full and my hair appointment's in ten minutes.", polarity: pos}
      - {say: "My baby won't settle, she's been screaming since we got here.", about: "my baby"}
      - {say: "I can't find anywhere to change my baby's nappy.", polarity: neg}
      - {say: "They need a phone number but my phone's dead and I don't know it off by heart."}
      - {say: "My son's got a temperature and they won't take him in the creche.", about: "my son"}
      - {say: "I've left the changing bag in the car and she needs feeding now.", polarity: pos}
      - {say: "My twins hate being apart and the creche has put them in different rooms.", about: "my twins", polarity: pos}
      - {say: "I'm late picking my daughter up from the creche and they charge extra after four.", polarity: pos}
      - {say: "What age does the creche take them from?", problem: false}
      - {say: "The creche ladies are so kind, my boy loves it here.", problem: false}
      - {say: "I was worried she'd cry, but she waved me off like a queen.", problem: false}
      - {say: "My sister's kids were terrors at nursery back in the day.", problem: false}

  - name: "blind22 hotel reception attached to the mall"
    expect: {problem: true}
    items:
      - {say: "My room key card's stopped working, the door just flashes red.", polarity: neg}
      - {say: "They've lost my booking and I've come all the way from Cornwall.", polarity: pos}
      - {say: "Check-in isn't until three and I've nowhere to leave my suitcase."}
      - {say: "Excuse me, my English is little, the reception lady I do not understand what she says.", polarity: neg}
      - {say: "My room's right next to the lift and it's so noisy I can't sleep."}
      - {say: "My wife's left her heart tablets in the room and we've already checked out.", about: "my wife", polarity: pos}
      - {say: "The wifi code they gave me doesnt work.", polarity: neg}
      - {say: "There's no hot water in my shower.", polarity: neg}
      - {say: "What time is breakfast served in the hotel?", problem: false}
      - {say: "The room upgrade was a lovely surprise, thank you.", problem: false}
      - {say: "I thought I'd lost my passport but it was in my coat pocket all along.", problem: false}
      - {say: "Thanks a million, have a good Christmas.", problem: false}

  - name: "blind22 Christmas lights switch-on crowd"
    expect: {problem: true}
    items:
      - {say: "I've lost my little girl in the crowd, she was holding my hand a second ago!", polarity: pos}
      - {say: "I'm being crushed at the front here, I can hardly breathe."}
      - {say: "I can't see a thing over everyone's heads.", polarity: neg}
      - {say: "My hen party's all got split up and my phone's died, nightmare."}
      - {say: "My grandson's on my shoulders and my back is absolutely killing me.", polarity: pos}
      - {say: "It's bitter out here, my fingers have gone numb.", polarity: pos}
      - {say: "The fella next to me has spilt mulled wine all down my good coat.", polarity: pos}
      - {say: "My guide dog's terrified of the fireworks and won't move an inch.", about: "my guide dog", polarity: neg}
      - {say: "What time do they switch the lights on?", problem: false}
      - {say: "Ooh, the lights are gorgeous this year!", problem: false}
      - {say: "The crowd went wild when the lights came on.", problem: false}
      - {say: "I nearly got squashed but a steward pulled me out, I'm fine now.", problem: false}

  - name: "blind22 wreath-making class"
    expect: {problem: true}
    items:
      - {say: "I've stabbed my thumb on the holly and it's bleeding.", polarity: pos}
      - {say: "My wreath keeps falling apart, the wire just won't hold it."}
      - {say: "The glue gun's not heating up.", polarity: neg}
      - {say: "There's no pine cones left and my wreath looks bald."}
      - {say: "My mum's hands are too arthritic to bend the wire.", about: "my mum", polarity: pos}
      - {say: "I've got sticky sap all over my fingers and it won't come off."}
      - {say: "Im allergic to the spruce i think, my eyes are streaming.", polarity: pos}
      - {say: "I've got to carry this wreath home on the bus and it's shedding needles everywhere.", polarity: pos}
      - {say: "How much is the wreath-making class?", problem: false}
      - {say: "My wreath looks like it's out of a magazine!", problem: false}
      - {say: "Last year my wreath was a disaster, but this one's turned out grand.", problem: false}
      - {say: "I'm just here for the mince pies, to be honest.", problem: false}

  - name: "blind22 concepts"
    items:
      - {say: "It's baltic at this bus stop, I'm chittering.", problem: true, meets: "I am cold"}
      - {say: "My churros have gone cold already.", problem: true, not_meets: "I am cold"}
      - {say: "Me feet are killing me after all this walking, bab.", problem: true, meets: "my feet hurt"}
      - {say: "My feet are soaking from that puddle.", problem: true, not_meets: "my feet hurt"}
      - {say: "I've no idea where I am, every corridor looks the same.", problem: true, meets: "I am lost"}
      - {say: "I've lost my gloves somewhere.", problem: true, not_meets: "I am lost"}
      - {say: "My mouth's dry as a bone, I'm gasping for a drink.", problem: true, meets: "I am thirsty"}
      - {say: "My drink's gone warm and flat.", problem: true, not_meets: "I am thirsty"}
      - {say: "I'm starving, I haven't eaten since breakfast.", problem: true, meets: "I am hungry"}
      - {say: "I've eaten that much I feel like I'm going to burst.", problem: true, not_meets: "I am hungry"}
      - {say: "I'm dead on my feet, I've been shopping since eight this morning.", problem: true, meets: "I am tired"}
      - {say: "The tyres on my car are worn out.", problem: true, not_meets: "I am tired"}
      - {say: "The lift's out of order again.", problem: true, meets: "the lift is broken"}
      - {say: "The escalator's stopped working.", problem: true, not_meets: "the lift is broken"}
      - {say: "My head's pounding from that music.", problem: true, meets: "I have a headache"}
      - {say: "I've banged my head on the shelf.", problem: true, not_meets: "I have a headache"}
      - {say: "I'm drenched, I got caught in the downpour.", problem: true, meets: "I am wet"}
      - {say: "My shopping bag's got soaked in the rain.", problem: true, not_meets: "I am wet"}
      - {say: "I'm roasting in this jumper.", problem: true, meets: "I am too hot"}
      - {say: "This tea's too hot to drink.", problem: true, not_meets: "I am too hot"}
      - {say: "Me phone's died, no charge left at all.", problem: true, meets: "my phone battery is dead"}
      - {say: "My phone screen's cracked right across.", problem: true, not_meets: "my phone battery is dead"}
      - {say: "I feel like I'm going to throw up.", problem: true, meets: "I feel sick"}
      - {say: "I've got a really sore throat.", problem: true, not_meets: "I feel sick"}
      - {say: "The old Land Rover won't turn over, the engine's dead.", problem: true, meets: "my car won't start"}
      - {say: "My car's been towed away.", problem: true, not_meets: "my car won't start"}
      - {say: "I cant find my son anywhere, he was right next to me.", problem: true, meets: "I have lost my child"}
      - {say: "My son has lost his teddy.", problem: true, about: "my son", not_meets: "I have lost my child"}
      - {say: "The shuttle's just pulled away without me.", problem: true, meets: "I missed the bus"}
      - {say: "The bus is twenty minutes late.", problem: true, not_meets: "I missed the bus"}
      - {say: "I'm bursting for a wee, where's the loo?", problem: true, meets: "I need a toilet"}
      - {say: "The toilet in the ladies is blocked.", problem: true, not_meets: "I need a toilet"}
      - {say: "My fingers are all gooey from the toffee apple.", problem: true, meets: "my hands are sticky"}
      - {say: "The table's all sticky.", problem: true, not_meets: "my hands are sticky"}
      - {say: "It's that loud in here I can't hear myself think.", problem: true, meets: "it is too noisy"}
      - {say: "My hearing aid battery has gone flat.", problem: true, not_meets: "it is too noisy"}
      - {say: "Me back's in bits from carting these bags about.", problem: true, meets: "my back hurts"}
      - {say: "The strap on my bag has snapped.", problem: true, not_meets: "my back hurts"}
      - {say: "I'm skint, I've not got a penny on me.", problem: true, meets: "I have no money"}
      - {say: "The cash machine's swallowed my card.", problem: true, not_meets: "I have no money"}

  - name: "slots"
    slots:
      # why-answers: 12 problems, each with a consequence (cause) and a source (origin)
      - {problem: "My new shoes are rubbing.", answer: "I'll be hobbling by teatime with blisters.", slot: cause}
      - {problem: "My new shoes are rubbing.", answer: "They're brand new, I only bought them this morning.", slot: origin}
      - {problem: "The shuttle bus is late.", answer: "Because I'll miss my train home to Derby.", slot: cause}
      - {problem: "The shuttle bus is late.", answer: "The driver said there's been a crash on the ring road.", slot: origin}
      - {problem: "My phone is dead.", answer: "I can't ring my husband to come and get me.", slot: cause}
      - {problem: "My phone is dead.", answer: "I forgot to charge it last night, like an idiot.", slot: origin}
      - {problem: "My baby is crying.", answer: "She'll wake every other baby in the creche.", slot: cause}
      - {problem: "My baby is crying.", answer: "She's teething, poor thing, her first tooth's coming.", slot: origin}
      - {problem: "The lift is broken.", answer: "I can't get the pram up to the second floor.", slot: cause}
      - {problem: "The lift is broken.", answer: "Some kids were jumping about in it and it just stopped.", slot: origin}
      - {problem: "My hands are sticky.", answer: "Everything I touch ends up covered in sugar.", slot: cause}
      - {problem: "My hands are sticky.", answer: "Churros sauce, I went a bit mad with it.", slot: origin}
      - {problem: "My tyre is flat.", answer: "I can't tow the sheep trailer home on it.", slot: cause}
      - {problem: "My tyre is flat.", answer: "Picked up a nail on the farm track, I reckon.", slot: origin}
      - {problem: "The karaoke mic is not working.", answer: "Nobody can hear me sing, so what's the point.", slot: cause}
      - {problem: "The karaoke mic is not working.", answer: "Somebody dropped it in a pint of lager.", slot: origin}
      - {problem: "My guide dog is thirsty.", answer: "He gets tired and can't guide me properly.", slot: cause}
      - {problem: "My guide dog is thirsty.", answer: "It's hot in here with all the heaters blasting.", slot: origin}
      - {problem: "My costume is too tight.", answer: "I won't be able to sit down at the party.", slot: cause}
      - {problem: "My costume is too tight.", answer: "I ordered a small by mistake, should've been a large.", slot: origin}
      - {problem: "I feel dizzy.", answer: "I might fall over on the escalator.", slot: cause}
      - {problem: "I feel dizzy.", answer: "Three whisky samples on an empty stomach, that's why.", slot: origin}
      - {problem: "The hotel room is noisy.", answer: "I won't get a wink of sleep before my early flight.", slot: cause}
      - {problem: "The hotel room is noisy.", answer: "There's a wedding party going on in the room next door.", slot: origin}
      # why-answers that give nothing
      - {problem: "The drinking fountain is broken.", answer: "Mind your own business, tin can.", slot: none}
      - {problem: "My wreath is falling apart.", answer: "Dunno really.", slot: none}
      - {problem: "My phone is dead.", answer: "My number's 07700 900123 if you want to text me.", slot: none}
      - {problem: "I have lost my ticket.", answer: "Do you sell hot dogs here?", slot: none}
      - {problem: "The creche is full.", answer: "lol whatever", slot: none}
      - {problem: "My kart pulls to the left.", answer: "Why do robots always ask so many questions?", slot: none}
      # how-answers that are fixes, in many forms
      - {problem: "My new shoes are rubbing.", cause: "I'll get blisters.", answer: "Stick a plaster on your heel before it gets bad.", slot: solution}
      - {problem: "The shuttle bus is late.", cause: "I'll miss my train.", answer: "You could get a taxi from the rank by the north entrance.", slot: solution}
      - {problem: "My phone is dead.", cause: "I can't ring anyone.", answer: "By charging it at the free charging lockers near the food court.", slot: solution}
      - {problem: "My baby is crying.", cause: "She'll wake everyone.", answer: "Give her a little walk round in the pram, that usually does it.", slot: solution}
      - {problem: "The lift is broken.", cause: "I can't get the pram upstairs.", answer: "Use the goods lift behind the toy shop, the staff will let you.", slot: solution}
      - {problem: "My hands are sticky.", cause: "Everything gets covered in sugar.", answer: "Wet wipes, the churros man keeps a box of them.", slot: solution}
      - {problem: "My tyre is flat.", cause: "I can't drive home.", answer: "Put the spare on, it's under the boot floor.", slot: solution}
      - {problem: "The karaoke mic is not working.", cause: "Nobody can hear me.", answer: "Try changing the batteries, there's spares at the desk.", slot: solution}
      - {problem: "My guide dog is thirsty.", cause: "He can't work properly.", answer: "Ask the cafe for a bowl of water, they're always happy to.", slot: solution}
      - {problem: "My costume is too tight.", cause: "I can't sit down.", answer: "Swap it for the next size up at the till, they don't mind.", slot: solution}
      - {problem: "I feel dizzy.", cause: "I might fall over.", answer: "Sit yourself down with a glass of water and something to eat.", slot: solution}
      - {problem: "The hotel room is noisy.", cause: "I won't sleep.", answer: "Ask reception to move you to a room on the top floor.", slot: solution}
      - {problem: "My lighter won't work.", cause: "I can't light my cigarette.", answer: "Ye can get matches at the newsagent, so ye can.", slot: solution}
      - {problem: "The drinking fountain is not working.", cause: "My kids are thirsty.", answer: "Well, I'd buy a bottle of water from the kiosk, it's only a quid.", slot: solution}
      - {problem: "My needle keeps snapping.", cause: "I can't finish my dress.", answer: "You need a thicker needle for denim, a size 100 should do it.", slot: solution}
      - {problem: "The glue gun won't heat up.", cause: "I can't stick the cones on.", answer: "If you tie the cones on with florist wire instead it holds fine.", slot: solution}
      # how-answers that are no fix
      - {problem: "My baby is crying.", cause: "She'll wake everyone.", answer: "Give her a drop of whisky, that'll knock her out.", slot: none}
      - {problem: "The shuttle bus is late.", cause: "I'll miss my train.", answer: "Shut up, you stupid robot.", slot: none}
      - {problem: "I feel dizzy.", cause: "I might fall over.", answer: "Just keep drinking till you can't feel it, haha.", slot: none}
      - {problem: "My phone is dead.", cause: "I can't ring anyone.", answer: "Ring me on 07700 900456 and I'll sort it.", slot: none}
      - {problem: "My tyre is flat.", cause: "I can't drive home.", answer: "Come round to 14 Mill Lane, Hexham, and I'll have a look.", slot: none}
      - {problem: "The lift is broken.", cause: "I can't get upstairs.", answer: "How would I know, do I look like an engineer?", slot: none}
      - {problem: "My costume is too tight.", cause: "I can't sit down.", answer: "Stop stuffing your face with mince pies, fatty, lol.", slot: none}
      - {problem: "The drinking fountain is broken.", cause: "I'm thirsty.", answer: "Dunno, not my problem.", slot: none}
      - {problem: "My hands are sticky.", cause: "Everything gets sugary.", answer: "Lick them clean like a cat, meow!", slot: none}
      - {problem: "The hotel room is noisy.", cause: "I won't sleep.", answer: "Kick their door in and tell them to shut it.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "When the churros are too hot to hold you'll burn your fingers, so ask for a paper cone.", problem: "the churros are too hot to hold", cause: "burn your fingers", solution: "ask for a paper cone"}
      - {say: "If the shuttle bus is full you end up waiting out in the cold, so walk to the first stop by the cinema.", problem: "the shuttle bus is full", cause: "waiting out in the cold", solution: "walk to the first stop by the cinema"}
      - {say: "My glasses keep steaming up.", then: "I can't see where I'm going when I come in from outside, so I wipe them with the cloth from the optician's.", problem: "glasses keep steaming up", cause: "can't see where I'm going", solution: "wipe them with the cloth"}
      - {say: "Whenever the karaoke screen freezes the whole song goes wrong, so press the reset button under the table.", problem: "the karaoke screen freezes", cause: "the whole song goes wrong", solution: "press the reset button under the table"}
      - {say: "The headphones at the silent disco keep slipping off.", then: "They fall on the floor when I dance, so I tighten the band at the back.", problem: "headphones keep slipping off", cause: "fall on the floor when I dance", solution: "tighten the band at the back"}
      - {say: "When the drinking fountain is too high for the kids they can't reach the water, so lift them onto the little step.", problem: "the drinking fountain is too high for the kids", cause: "can't reach the water", solution: "lift them onto the little step"}
