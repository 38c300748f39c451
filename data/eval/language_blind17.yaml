# Language evaluation set "blind17".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicons, tests or other eval sets
# of the project were read, and the system was not run before the labels were fixed.
# Settings: indoor skate park, board-game cafe, laser tag arena, vintage record fair,
#   Christmas tree lot, pancake stall, sunglasses kiosk, evening market, children's choir
#   rehearsal, volunteer desk, sleep/mattress demo, watch repair kiosk, chocolate shop.
# Speakers: teenagers and a child, parents, a carer, an older formal speaker, learners of
#   English, Cockney, Yorkshire, Geordie/Northern, Welsh, Irish, Scottish, Caribbean (Jamaican),
#   Nigerian (Pidgin), Australian and American speakers; typos, no apostrophes, texting
#   abbreviations, hedges, rambling, sarcasm.
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with
#                    them, here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words, negated trouble ("nothing wrong"), facts nobody is troubled
#                    by, thanks and goodbyes.
#   about:    whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working),
#             pos otherwise; given only where clear.
#   concepts: meets = a concept the utterance's problem is an instance of; not_meets = a near
#             miss it must not be taken for.
#   slots:    answer to "Why is that a problem?" (no cause given): cause = consequence,
#             origin = where it came from, none = refusal/joke/insult/private info/unrelated/
#             dunno/question. With a cause given, the answer to "How can it be solved?":
#             solution = a fix, none = as above (and harmful "fixes").
#   lessons:  one sentence (or two turns with `then`) teaching a whole problem/cause/solution.

sections:
  - name: "blind17 skate park"
    expect: {problem: true}
    items:
      - {say: "My board's wheels keep seizing up, I can barely roll.", polarity: pos}
      - "Me wrist is killin' me after I stacked it on the half-pipe."
      - {say: "My little girl's helmet is way too big, it keeps slipping over her eyes.", about: "my little girl"}
      - "i cant get this grip tape to stick its peeling off everywhere"
      - {say: "The mini ramp's shut for repairs and we came all the way from Dudley for it.", polarity: neg}
      - "Ngl my knee pads are so tight they're cutting off my circulation"
      - "Bro my deck just snapped clean in half"
      - "I can't find my board anywhere, I left it by the benches."
      - {say: "I came off last week but it's totally healed now.", problem: false}
      - {say: "Landed my first kickflip today!!", problem: false}
      - {say: "Where do I hire pads and a helmet?", problem: false}
      - {say: "My brother broke his arm skating in Leeds back in 2015.", problem: false}
      - {say: "That bowl is sick, mate.", problem: false}
      - {say: "Nearly ate it on the rail but I caught myself, all good.", problem: false}
      - {say: "Nothing's wrong, I'm just watching the lads.", problem: false}

  - name: "blind17 board-game cafe"
    expect: {problem: true}
    items:
      - "We've lost half the pieces from this box so we can't play."
      - "The table's that wobbly the tower keeps falling over before anyone touches it."
      - {say: "My nan's with us and she can't read the tiny print on the cards.", about: "my nan", polarity: neg}
      - "we've been waiting forty minutes for a table and the kids are getting restless"
      - "Nobody explained the rules and we're totally lost, to be honest."
      - "I've spilt my coffee all over the score sheet."
      - "The kids are fighting over the dice and I've got a banging headache."
      - "Mi cyaan understand dis rule book at all, di whole ting write inna German."
      - {say: "This game is killing me, I'm laughing so hard.", problem: false}
      - {say: "Can we get a pot of tea and the one with the dragons, please?", problem: false}
      - {say: "We won! First time ever I've beaten my dad.", problem: false}
      - {say: "My mate in Perth reckons this game is rubbish.", problem: false}
      - {say: "The games for sale are on the shelf by the door.", problem: false}
      - {say: "You're going down, sis, prepare to be destroyed.", problem: false}

  - name: "blind17 laser tag"
    expect: {problem: true}
    items:
      - {say: "My vest keeps beeping but it isn't registering any hits.", polarity: neg}
      - "It's pitch black in there and I've banged my shin on a barrier."
      - {say: "My son's scared of the dark and he won't go in.", about: "my son"}
      - "The smoke machine's making me cough like mad."
      - "Ugh my trainers keep slipping on that floor, I've gone over twice."
      - {say: "i think my gun is broke it wont fire", polarity: neg}
      - {say: "Aye, ma wee one's greetin cos she's lost her team wristband.", about: "ma wee one"}
      - "My glasses keep steaming up in there and I can't see a thing."
      - {say: "We got absolutely destroyed by the other team, ha!", problem: false}
      - {say: "My glasses steamed up in the arena but they've cleared now.", problem: false}
      - {say: "How much is it for two games?", problem: false}
      - {say: "I'm dead, they shot me in the first minute.", problem: false}
      - {say: "The birthday boy had a brilliant time, cheers.", problem: false}
      - {say: "Laser tag was invented in the seventies, apparently.", problem: false}

  - name: "blind17 record fair"
    expect: {problem: true}
    items:
      - {say: "This record I just bought is warped, it won't sit flat on the deck.", polarity: neg}
      - "Me arms are droppin' off carryin' all these crates of vinyl."
      - "I've got no cash and the stalls only take cash."
      - "Someone's trod on my foot and I think my toe's bleeding."
      - "The sleeve on this LP is torn and the fella still wants full price."
      - "I think this pressing might be a fake, the label looks wrong."
      - {say: "cant find anywhere to plug in and test this turntable", polarity: neg}
      - "So like, I bought this 45 and it skips, like, every few seconds? Kinda annoying."
      - {say: "Found the Bowie album I've been after for twenty years!", problem: false}
      - {say: "Vinyl's making a proper comeback, innit.", problem: false}
      - {say: "My dad lost his whole collection in a flood in the eighties.", problem: false}
      - {say: "This track is an absolute killer.", problem: false}
      - {say: "Is there a stall for jazz?", problem: false}
      - {say: "Thanks for your help, see you next year.", problem: false}

  - name: "blind17 Christmas tree lot"
    expect: {problem: true}
    items:
      - {say: "The tree we picked won't fit in the car.", polarity: neg}
      - "My hands are covered in sap and it won't come off."
      - "Needles everywhere already and we only bought it an hour ago!"
      - "We've come without a saw and the trunk's too long for our stand."
      - {say: "My husband's allergic to the pine and he's sneezing his head off.", about: "my husband"}
      - "Y'all, that netting machine just ripped the branches off our tree."
      - "Ey up, this tree's that heavy I can't get it on t' roof rack."
      - "We've measured wrong, the tree's a foot taller than our ceiling."
      - {say: "Last year's tree was dead by the twentieth, but that's history.", problem: false}
      - {say: "Smells amazing out here, proper Christmassy.", problem: false}
      - {say: "Do you deliver trees to Harrogate?", problem: false}
      - {say: "My neighbour back home always buys a plastic one.", problem: false}
      - {say: "It went through the front door in the end, phew.", problem: false}
      - {say: "I'm not bothered about the needles, honestly, we've got a hoover.", problem: false}

  - name: "blind17 pancake stall"
    expect: {problem: true}
    items:
      - "I've burnt my tongue on the pancake, it was proper hot."
      - "The queue's massive and my break ends in ten minutes."
      - "There's nowhere to sit and I've got a plate in each hand."
      - {say: "My daughter's got a nut allergy and everything here has hazelnut spread.", about: "my daughter"}
      - "Oh great, chocolate sauce all down my white shirt. Brilliant."
      - "Dem say di batter don finish and we don queue for thirty minutes o."
      - {say: "gluten free?? none?? im coeliac so i cant eat any of this", polarity: neg}
      - "The lemon's squirted in my eye and it stings like anything."
      - {say: "Best crepe I've had since Paris!", problem: false}
      - {say: "Can I get lemon and sugar, please?", problem: false}
      - {say: "Pancake Day isn't till February anyway.", problem: false}
      - {say: "I nearly dropped it but I caught it, lol.", problem: false}
      - {say: "My cousin in Lagos runs a pancake shop.", problem: false}
      - {say: "Cheers, that was lush. Bye now!", problem: false}

  - name: "blind17 sunglasses kiosk"
    expect: {problem: true}
    items:
      - "The lights in here are giving me a headache and I forgot my tinted glasses."
      - "These sunglasses pinch behind my ears."
      - "I need my glasses fixed before my flight tonight and the repair counter's shut."
      - {say: "One of the lenses popped out and I can't get it back in.", polarity: neg}
      - "I've scratched my Ray-Bans right across the middle."
      - "G'day, these shades keep sliding down my nose, bloody annoying."
      - "I'm off skiing tomorrow and I've snapped the arm off my goggles, I need new ones today."
      - {say: "I look great in these, don't I?", problem: false}
      - {say: "Do you do prescription lenses?", problem: false}
      - {say: "I got sunburnt in Spain in August but that's long gone.", problem: false}
      - {say: "The future's so bright I gotta wear shades!", problem: false}
      - {say: "My sister lost her sunglasses on holiday last year.", problem: false}
      - {say: "There's nothing wrong with my old pair, I just fancy a change.", problem: false}

  - name: "blind17 evening market"
    expect: {problem: true}
    items:
      - {say: "It's getting dark and I can't see the prices on the stalls.", polarity: neg}
      - "I'm frozen stood here, should've brought gloves."
      - "My phone's about to die and I need it to pay."
      - {say: "Me mam's feet are in bits from walking round, she needs to sit down.", about: "me mam"}
      - "The stall I came for has packed up already."
      - "Sorry to bother you, only my grandson's wandered off and I can't see him."
      - "Its raining and theres no cover over the stalls and my bags getting soaked"
      - "I've lost my mate in the crowd and my phone's got no signal. Two things at once, typical."
      - {say: "The market's on every Thursday till nine.", problem: false}
      - {say: "Lovely atmosphere tonight, the lights are gorgeous.", problem: false}
      - {say: "That halloumi wrap was to die for.", problem: false}
      - {say: "Where's the bloke with the olives tonight?", problem: false}
      - {say: "Thought I'd lost my purse but it was in my other pocket.", problem: false}
      - {say: "Right, that's me done, night night.", problem: false}

  - name: "blind17 children's choir rehearsal"
    expect: {problem: true}
    items:
      - "Miss, I've lost my song sheet and we're on next!"
      - "My throat's all scratchy and I can't hit the high notes."
      - {say: "My son's got stage fright and he won't go up with the others.", about: "my son"}
      - {say: "I cannot hear the piano from the back row at all.", polarity: neg}
      - "the tinsel on my costume is really itchy"
      - "Me shoes are pinching something rotten and we've got another hour to go."
      - {say: "I'm a carer for Jamie, he's autistic and the noise in here is too much for him.", about: "Jamie"}
      - "Ive been stood here an hour and I really need a wee"
      - {say: "They sang beautifully, I'm so proud.", problem: false}
      - {say: "What time does the concert start?", problem: false}
      - {say: "I used to sing in a choir when I was a girl, sixty years ago.", problem: false}
      - {say: "Break a leg, kids!", problem: false}
      - {say: "No problems at all, the children are angels today.", problem: false}
      - {say: "The conductor's cold was awful last week, but she's fine now.", problem: false}

  - name: "blind17 volunteer desk"
    expect: {problem: true}
    items:
      - "I signed up to volunteer but nobody's here to tell me where to go."
      - {say: "My lanyard snapped and I can't get through the staff door without my badge.", polarity: neg}
      - "I have been standing at this desk for four hours and my legs are aching terribly."
      - "the collection tins jammed, cant get the lid off"
      - "Excuse me, I am new in this country and I no understand this form, is very difficult."
      - "We've run out of the leaflets and there's a crowd waiting for them."
      - {say: "I'd love to help out at the food drive, how do I join?", problem: false}
      - {say: "Thanks for all you do, you lot are stars.", problem: false}
      - {say: "We raised over two thousand pounds last weekend!", problem: false}
      - {say: "A colleague of mine volunteered in Kenya once and got terribly ill.", problem: false}
      - {say: "Ach, I was in a right bind this morning, but Sandra sorted it.", problem: false}
      - {say: "The desk opens at ten on Sundays.", problem: false}

  - name: "blind17 sleep demo"
    expect: {problem: true}
    items:
      - "I've not slept properly in weeks, I keep waking at three."
      - "Even lying on this demo bed my back's still killing me."
      - "This pillow's far too high, my neck's gone all cricked."
      - "Ah sure I'm wrecked, the baby had us up all night."
      - "Forgive me, young man, but I find these mattresses far too soft; I simply sink into them."
      - {say: "I could sleep on this all day, it's heavenly.", problem: false}
      - {say: "How much is the king-size memory foam?", problem: false}
      - {say: "I used to have insomnia but it sorted itself out years ago.", problem: false}
      - {say: "I slept like a log last night for once.", problem: false}
      - {say: "My uncle in Cork swears by a hard mattress.", problem: false}
      - {say: "Sleep on it, as they say, and come back tomorrow.", problem: false}

  - name: "blind17 watch repair kiosk"
    expect: {problem: true}
    items:
      - "Me watch has stopped, I reckon the battery's gone."
      - "The strap's broken and the buckle's fallen off somewhere."
      - "There's condensation inside the glass since I went swimming."
      - "The battery you put in last week has died already."
      - {say: "My grandad's pocket watch won't wind, he's sat just over there.", about: "my grandad", polarity: neg}
      - {say: "its 10 mins fast and i cant work out how to change it", polarity: pos}
      - "Howay, the clasp on me watch keeps popping open, I'll lose it."
      - {say: "Gorgeous watch, is it vintage?", problem: false}
      - {say: "Do you change batteries while I wait?", problem: false}
      - {say: "Time flies when you're having fun!", problem: false}
      - {say: "It was running slow last week but you fixed it, works perfect now.", problem: false}
      - {say: "Nothing wrong with it, I just want it cleaned.", problem: false}
      - {say: "My late father's watch stopped the day he died, funny that.", problem: false}

  - name: "blind17 chocolate shop"
    expect: {problem: true}
    items:
      - "My chocolates have melted in the bag, it's too warm in here."
      - {say: "I'm diabetic and I can't find anything sugar-free.", polarity: neg}
      - "The gift box I ordered isn't ready and it's for tonight."
      - "Tidy shop, but there's no price on any of these, I can't tell what anything costs, see."
      - {say: "My little boy's eaten too much and says his tummy hurts.", about: "my little boy"}
      - "I dropped the box and half the truffles have smashed."
      - "It's that crowded in here I can't even get near the counter."
      - {say: "These truffles are sinful!", problem: false}
      - {say: "What's the difference between the seventy and the eighty-five percent?", problem: false}
      - {say: "This fudge is wicked, bruv.", problem: false}
      - {say: "My gran ran a sweet shop in Swansea in the sixties.", problem: false}
      - {say: "Chocolate was once used as money, did you know?", problem: false}
      - {say: "I thought the box would melt in the car but it survived, yay.", problem: false}

  - name: "blind17 concepts"
    expect: {problem: true}
    items:
      - {say: "The tree's shedding needles all over the car.", meets: "tree dropping needles", not_meets: "tree too tall"}
      - {say: "The tree's scraping the ceiling, we can't get the star on.", meets: "tree too tall", not_meets: "tree dropping needles"}
      - {say: "My hands are all sticky with resin off the trunk.", meets: "sap on hands", not_meets: "cold hands"}
      - {say: "Me fingers are numb, it's baltic out here.", meets: "cold hands", not_meets: "sap on hands"}
      - {say: "I scalded my mouth on the filling.", meets: "burnt mouth", not_meets: "nut allergy"}
      - {say: "There's hazelnut in everything and my lad can't have nuts.", meets: "nut allergy", not_meets: "burnt mouth"}
      - {say: "My watch isn't ticking any more.", meets: "watch stopped", not_meets: "broken watch strap"}
      - {say: "The clasp snapped and my watch keeps falling off my wrist.", meets: "broken watch strap", not_meets: "watch stopped"}
      - {say: "My vest isn't counting any of my hits.", meets: "laser vest not working", not_meets: "laser gun not firing"}
      - {say: "I pull the trigger and nothing happens.", meets: "laser gun not firing", not_meets: "laser vest not working"}
      - {say: "I'm knackered, I've been awake since four.", meets: "tired", not_meets: "back pain"}
      - {say: "My lower back aches every single morning.", meets: "back pain", not_meets: "tired"}
      - {say: "The record jumps every few seconds.", meets: "record skipping", not_meets: "torn sleeve"}
      - {say: "The cover of this album is ripped down one side.", meets: "torn sleeve", not_meets: "record skipping"}
      - {say: "I can't make out the price tags in this light.", meets: "too dark to see", not_meets: "too cold"}
      - {say: "Me teeth are chattering stood here.", meets: "too cold", not_meets: "too dark to see"}
      - {say: "These shades dig in behind my ears.", meets: "sunglasses too tight", not_meets: "sunglasses too loose"}
      - {say: "These sunnies keep slipping off my nose whenever I look down.", meets: "sunglasses too loose", not_meets: "sunglasses too tight"}
      - {say: "My voice keeps cracking on the high bit.", meets: "can't reach high notes", not_meets: "can't hear the piano"}
      - {say: "From back here the piano's just a mumble.", meets: "can't hear the piano", not_meets: "can't reach high notes"}
      - {say: "The queue hasn't moved in twenty minutes and I'm due back at work.", meets: "long queue", not_meets: "sold out"}
      - {say: "They've run out of batter, there's none left at all.", meets: "sold out", not_meets: "long queue"}

  - name: "slots"
    slots:
      # answer to "Why is that a problem?" (no cause given)
      - {problem: "My board's wheels keep seizing up.", answer: "I'll come off and smash my face in.", slot: cause}
      - {problem: "My wrist is killing me.", answer: "I came off on the half-pipe.", slot: origin}
      - {problem: "The tree won't fit in the car.", answer: "We'll have to leave it here and come back for it.", slot: cause}
      - {problem: "My hands are covered in sap.", answer: "From carrying the tree over to the netting machine.", slot: origin}
      - {problem: "I've burnt my tongue.", answer: "cos i bit into the pancake straight off the griddle", slot: origin}
      - {problem: "The queue's massive.", answer: "I'll be late back to work, won't I.", slot: cause}
      - {problem: "My vest isn't registering hits.", answer: "We'll lose the game for sure.", slot: cause}
      - {problem: "My watch has stopped.", answer: "I'll miss my train.", slot: cause}
      - {problem: "There's condensation inside my watch.", answer: "I wore it in the pool yesterday.", slot: origin}
      - {problem: "My neck is cricked.", answer: "Slept funny on a hotel pillow.", slot: origin}
      - {problem: "I can't see the prices.", answer: "I'll end up paying way over the odds.", slot: cause}
      - {problem: "My phone's about to die.", answer: "My number's 07700 900123 if you want to text me.", slot: none}
      - {problem: "I can't get through the staff door.", answer: "The door code is 4471, by the way.", slot: none}
      - {problem: "My throat's scratchy.", answer: "Why do you care, tin can?", slot: none}
      - {problem: "The record is warped.", answer: "Dunno really.", slot: none}
      - {problem: "These sunglasses pinch.", answer: "Why is anything a problem? Deep, innit.", slot: none}
      - {problem: "The choir can't hear the piano.", answer: "We'll all come in at the wrong time.", slot: cause}
      - {problem: "My son has stage fright.", answer: "He won't sing and he's been practising for weeks.", slot: cause}
      - {problem: "I've not slept in weeks.", answer: "The neighbours have been drilling every night.", slot: origin}
      - {problem: "My chocolates have melted.", answer: "It's roasting in this shopping centre.", slot: origin}
      - {problem: "My chocolates have melted.", answer: "They're a present and they'll look a right mess.", slot: cause}
      - {problem: "The collection tin is jammed.", answer: "I live at 14 Acacia Avenue, come round and see.", slot: none}
      - {problem: "The stall's packed up.", answer: "You're a useless heap of bolts.", slot: none}
      - {problem: "My lanyard snapped.", answer: "What's it to you?", slot: none}
      - {problem: "The tinsel is itchy.", answer: "it makes me scratch and then my neck goes all red", slot: cause}
      - {problem: "My bag's getting soaked.", answer: "Did you see the match last night?", slot: none}
      - {problem: "The gift box isn't ready.", answer: "It's for my wife's birthday dinner tonight and I'll look a fool.", slot: cause}
      # with the cause given: answer to "How can it be solved?"
      - {problem: "The tree won't fit in the car.", cause: "We'll have to leave it.", answer: "Get them to net it tight and tie it on the roof.", slot: solution}
      - {problem: "My hands are covered in sap.", cause: "Everything I touch gets sticky.", answer: "Rub a bit of hand cream in, it lifts right off.", slot: solution}
      - {problem: "Needles are falling off the tree.", cause: "The car will be full of them.", answer: "By giving it a good shake before you load it.", slot: solution}
      - {problem: "I've burnt my tongue.", cause: "It stings.", answer: "Sip some cold milk.", slot: solution}
      - {problem: "The queue's massive.", cause: "I'll be late back.", answer: "Order ahead on the app and skip the line.", slot: solution}
      - {problem: "The queue's massive.", cause: "I'll be late back.", answer: "No clue, sorry.", slot: none}
      - {problem: "My vest isn't registering hits.", cause: "We'll lose.", answer: "Swap it at the desk for a fresh one.", slot: solution}
      - {problem: "My gun won't fire.", cause: "I can't play.", answer: "Shoot the marshal instead, lol.", slot: none}
      - {problem: "My watch has stopped.", cause: "I'll miss my train.", answer: "Get the battery swapped at the kiosk, takes five minutes.", slot: solution}
      - {problem: "My watch has stopped.", cause: "I'll miss my train.", answer: "Just check the time on your phone.", slot: solution}
      - {problem: "My strap broke.", cause: "I'll lose the watch.", answer: "My PIN's 2580, use my card to pay for a new one.", slot: none}
      - {problem: "My neck is cricked.", cause: "I can't turn my head.", answer: "Try a lower pillow.", slot: solution}
      - {problem: "I can't sleep.", cause: "I'm exhausted at work.", answer: "Keep your phone out of the bedroom.", slot: solution}
      - {problem: "I can't sleep.", cause: "I'm exhausted at work.", answer: "Take a handful of your nan's sleeping pills.", slot: none}
      - {problem: "I can't see the prices.", cause: "I'll overpay.", answer: "Use the torch on your phone.", slot: solution}
      - {problem: "I'm frozen.", cause: "I'll catch a cold.", answer: "Grab a hot chocolate from the van by the entrance, warms you right up.", slot: solution}
      - {problem: "My bag's getting soaked.", cause: "My shopping will be ruined.", answer: "Ask the veg man for a spare carrier to go over it.", slot: solution}
      - {problem: "I've lost my song sheet.", cause: "I won't know the words.", answer: "Share with the kid next to you.", slot: solution}
      - {problem: "My throat's scratchy.", cause: "I can't hit the high notes.", answer: "Honey and warm water, always works for me.", slot: solution}
      - {problem: "My throat's scratchy.", cause: "I can't hit the high notes.", answer: "Why are you asking me? You're the robot.", slot: none}
      - {problem: "The record is warped.", cause: "It won't play.", answer: "Take it back to the stall and ask for a swap.", slot: solution}
      - {problem: "The record is warped.", cause: "It won't play.", answer: "Smash it over the seller's head.", slot: none}
      - {problem: "These sunglasses slide down my nose.", cause: "I can't see properly.", answer: "Get the kiosk to tighten the arms.", slot: solution}
      - {problem: "I can't find sugar-free chocolate.", cause: "I can't buy anything for myself.", answer: "Ask at the till, they keep the sugar-free bars behind the counter.", slot: solution}
      - {problem: "My chocolates have melted.", cause: "The present will look a mess.", answer: "Pop them in the cafe fridge for ten minutes.", slot: solution}
      - {problem: "I can't understand the form.", cause: "I can't sign up.", answer: "Ask for the Polish version, they have them at the desk.", slot: solution}
      - {problem: "My son won't go up with the choir.", cause: "He'll miss the concert.", answer: "Let him stand on the end next to his mate.", slot: solution}
      - {problem: "The tinsel is itchy.", cause: "My neck goes red.", answer: "I dunno, ask my mum.", slot: none}
      - {problem: "The mini ramp is shut.", cause: "We've come all this way for nothing.", answer: "Use the beginners' bowl round the back instead, it's open.", slot: solution}

  - name: "lessons"
    lessons:
      - {say: "If your skateboard wheels seize up, you'll fall off, so put a drop of oil on the bearings.", problem: "skateboard wheels seize up", cause: "you'll fall off", solution: "put a drop of oil on the bearings"}
      - {say: "If the tree won't fit in the car, you can't get it home, so have it netted and tie it on the roof.", problem: "tree won't fit in the car", cause: "you can't get it home", solution: "have it netted and tie it on the roof"}
      - {say: "My watch keeps stopping.", then: "I end up late for everything, so I get the battery changed at the kiosk.", problem: "watch keeps stopping", cause: "I end up late for everything", solution: "get the battery changed at the kiosk"}
      - {say: "If you burn your tongue on a pancake, it stings for ages, so sip cold milk straight away.", problem: "burn your tongue on a pancake", cause: "it stings for ages", solution: "sip cold milk straight away"}
      - {say: "I can't see the prices at the evening market.", then: "I end up overpaying, so I use the torch on my phone.", problem: "can't see the prices at the evening market", cause: "I end up overpaying", solution: "use the torch on my phone"}
      - {say: "When your sunglasses slide down your nose you can't see properly, so get the arms tightened.", problem: "sunglasses slide down your nose", cause: "you can't see properly", solution: "get the arms tightened"}
