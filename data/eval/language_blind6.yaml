# Blind language evaluation set (blind6), written on 23 December 2026 without reading the robot's
# code, lexicons, data files, dialogue suites, tests or other eval files: only the product
# background, the suite format and the item format (a few lines of language_blind5.yaml, whose
# utterances are not reused).
# Utterances as mall visitors say them: car park and cars, buses, trains and taxis, cafes and
# restaurants, returns, sizes and fitting rooms, toilets and baby changing, children and babies,
# elderly relatives and access (wheelchairs, prams, walking sticks, hearing aids), pets, weather at
# the entrance and temperature indoors, health niggles and small injuries, phones and payments,
# lost property, queues, noise and crowds, allergies and diets, clothes, shoes and spills, being
# late, tired, bored, hungry or thirsty. British and American, young and old, terse and chatty,
# typos, missing apostrophes, lowercase, slang, interjections and emoji; about 40% of the items
# state no problem (good news, compliments, questions and directions, small talk, trouble that is
# over or averted, trouble of someone absent or long ago, figurative trouble words, negated
# trouble). Same item format as language.yaml:
#   say, problem (true/false), meets, not_meets, polarity (pos/neg), about; section `slots` holds
#   slot tests {problem, cause?, answer, slot: cause|origin|solution|none}.
sections:
  - name: blind6 car park and cars
    expect: {problem: true}
    items:
      - "the exit barrier won't lift and there's a line of cars honking behind me"
      - "Somebody's dinged my door in the car park and just driven off"
      - "ive left my headlights on all day, bet the battery's flat"
      - "The pay station only takes the app and I haven't got a smartphone"
      - "Some idiot's parked so close I can't get my door open"
      - "I've locked the keys in the car, I can literally see them on the seat 🤦"
      - "all the parent and child spaces are taken by people with no kids"
      - "the petrol light's been on for ten miles and I've no clue where the nearest garage is"

  - name: blind6 buses, trains and taxis
    expect: {problem: true}
    items:
      - "just missed the 42 by like ten seconds and the next one's not for an hour"
      - "My train's been cancelled and the replacement bus is a joke"
      - "the tram was so packed we couldn't even get on"
      - "The driver wouldn't take a tenner, exact change only, so I'm stuck here"
      - "uber says 25 min wait and the surge pricing is insane rn"
      - "I've no idea which bus goes back to the station from here"
      - "my bus pass ran out yesterday and I've only got a card on me"

  - name: blind6 cafes and restaurants
    expect: {problem: true}
    items:
      - "been waiting forty minutes for our pizzas and the kids are going feral"
      - "This latte's lukewarm, I specifically asked for extra hot"
      - "the waiter's been ignoring us for ages, we can't even get the bill"
      - "Eww there's a hair in my soup"
      - "The café's run out of oat milk and I can't have dairy"
      - "they've charged us for three desserts and we only had two"
      - "there's nowhere in this food hall that does anything halal"
      - "the table's wobbling and my drink keeps sloshing over the side"
      - "my steak's still pink in the middle, i asked for well done"

  - name: blind6 returns, sizes and fitting rooms
    expect: {problem: true}
    items:
      - "they'll only give me a credit note, not a refund, and I never shop there"
      - "Can't find these jeans in a 14 anywhere, every shop's sold out"
      - "The security tag's still on the dress I bought and the alarm went off at the door"
      - "these boots felt fine in the shop but now they're a size too small"
      - "the curtain in the fitting room won't close properly, everyone can see in"
      - "bought the wrong size for my grandsons birthday and the party's tomorrow"
      - "The till receipt's faded and now they say they can't read it"
      - "the zip on this dress is stuck and I'm in the changing room, help 😩"

  - name: blind6 toilets, babies and children
    expect: {problem: true}
    items:
      - "the baby's done a massive poo and I've got no wipes left"
      - "all the toilets on this floor are shut for cleaning and I really need to go"
      - "There's no lock on the cubicle door"
      - "my daughter's got her finger stuck in the gap in the bench"
      - "the hand dryer's broke and there's no paper towels"
      - "my toddler is having a full meltdown in the middle of the shop"
      - "i need somewhere quiet to breastfeed and theres nowhere"
      - "the kids keep running off in different directions, I can't watch both at once"

  - name: blind6 elderly relatives and access
    expect: {problem: true}
    items:
      - "the disabled toilet's locked and nobody seems to have the key"
      - "The ramp's blocked by a delivery van so I can't get the chair in"
      - "me mam's left her walking stick on the bus"
      - "I use a walking frame and these automatic doors shut far too fast"
      - "the lift's so tiny the pram and the wheelchair won't both fit"
      - "There's nowhere to sit and my legs are giving out, I'm 84 you know"
      - "Can't read a single sign in here, the writing's far too small for my eyes"

  - name: blind6 pets
    expect: {problem: true}
    items:
      - "my puppy keeps pulling on the lead and nearly tripped someone up"
      - "the handle on the cat carrier's snapped and she's yowling her head off"
      - "dogs aren't allowed in the shop and I've got nobody to hold him"
      - "the dog's got into a bin and eaten god knows what"
      - "my dogs shaking like a leaf, he hates the automatic doors"

  - name: blind6 weather and temperature
    expect: {problem: true}
    items:
      - "It's absolutely sheeting down and I'm parked miles away"
      - "the wind's just turned my brolly inside out"
      - "it's like a sauna in this shop, I'm sweating right through my shirt"
      - "They've got the aircon on arctic, my fingers have gone numb"
      - "the steps by the entrance are covered in ice, I nearly went flying"
      - "there's a horrible draught every time the doors open, it's freezing in this queue"
      - "the sun's blazing out there and I've forgotten my sun cream"

  - name: blind6 health niggles and small injuries
    expect: {problem: true}
    items:
      - "Ow ow ow, just stubbed my toe on that display stand"
      - "got a splinter off the bench and it's gone right under my nail"
      - "my contact lens has folded up in my eye"
      - "I think a wasp just got me on the arm"
      - "I've got a migraine coming on, the lights in here are so bright"
      - "my period's started and I haven't got anything with me"
      - "feeling really faint, I skipped breakfast"
      - "I cut my finger on the packaging and it won't stop bleeding"
      - "Ugh, heartburn again, shouldn't have had that curry"

  - name: blind6 phones and payments
    expect: {problem: true}
    items:
      - "apple pay keeps failing at the till"
      - "my phone's overheating and keeps switching itself off"
      - "the QR code for the menu won't scan"
      - "I've dropped my phone down the gap by the escalator!!"
      - "my banking app logged me out and I can't get the code cos there's no signal"
      - "The parking app crashes every time I try to pay"

  - name: blind6 lost property, queues, noise and crowds
    expect: {problem: true}
    items:
      - "my son's left his coat in one of the shops and we can't remember which one"
      - "I've lost my wedding ring, I think it slipped off when I was washing my hands"
      - "the queue for the post office goes right out the door"
      - "they're drilling right next to the cafe, I can't hear myself think"
      - "it's heaving in here, can't move for people"
      - "Lost my AirPods case somewhere, I had it at lunch"
      - "someone's walked off with my shopping bag by mistake"
      - "some kid's been screaming for twenty minutes straight"

  - name: blind6 clothes, spills, late, tired, bored, hungry
    expect: {problem: true}
    items:
      - "the sole's come off my shoe and it's flapping about"
      - "I've sat in something wet and now it looks like I've wet myself 😳"
      - "I'm so late for my dentist appointment, the traffic was mental"
      - "im starving, havent eaten since breakfast"
      - "I'm gasping for a cuppa"
      - "I'm dead on my feet, been shopping since ten"
      - "a button's just pinged off my trousers"
      - "I'm meant to be picking the kids up in ten minutes and I'm stuck in this queue"
      - "blimey I'm bored, how long can one person look at lamps"

  - name: blind6 same problem other words
    expect: {problem: true}
    items:
      - {say: "I'm absolutely parched", meets: "I am thirsty", not_meets: "I am hungry"}
      - {say: "my stomach's rumbling like mad", meets: "I am hungry", not_meets: "I feel sick"}
      - {say: "I feel like I'm gonna throw up", meets: "I feel sick", not_meets: "I am hungry"}
      - {say: "I could fall asleep standing up", meets: "I am tired", not_meets: "I am bored"}
      - {say: "there's nothing to do and I'm bored stiff", meets: "I am bored", not_meets: "I am tired"}
      - {say: "it's roasting in here", meets: "I am too hot", not_meets: "I am cold"}
      - {say: "I'm chilled to the bone", meets: "I am cold", not_meets: "I am too hot"}
      - {say: "Can't for the life of me remember where I left the car", meets: "I can't find my car", not_meets: "my car won't start"}
      - {say: "The car's dead, it won't even turn over", meets: "my car won't start", not_meets: "I can't find my car"}
      - {say: "I've got a puncture, the front tyre's completely flat", meets: "my car has a flat tyre", not_meets: "my car battery is flat"}
      - {say: "car won't start, I think I left the lights on and drained the battery", meets: "my car battery is flat", not_meets: "my car has a flat tyre"}
      - {say: "the bus pulled off just as I got to the stop", meets: "I missed the bus", not_meets: "the bus is late"}
      - {say: "the 7:15 still hasn't turned up, it's twenty minutes late", meets: "the bus is late", not_meets: "I missed the bus"}
      - {say: "This dress is too tight, I can't breathe in it", meets: "the dress is too small", not_meets: "the dress is too long"}
      - {say: "These trousers are dragging on the floor", meets: "the trousers are too long", not_meets: "the trousers are too tight"}
      - {say: "they said no refund without the receipt and I binned it", meets: "I lost the receipt", not_meets: "I lost my wallet"}
      - {say: "My purse has gone, it was in my bag a minute ago", meets: "I lost my purse", not_meets: "I lost the receipt"}
      - {say: "The baby's nappy is full and it stinks", meets: "the baby needs a nappy change", not_meets: "the baby is hungry"}
      - {say: "She's screaming for her milk", meets: "the baby is hungry", not_meets: "the baby needs a nappy change"}
      - {say: "My son's nose won't stop bleeding", meets: "my son has a nosebleed", not_meets: "my son has a runny nose"}
      - {say: "our Jack's got snot everywhere, his nose is like a tap", meets: "my son has a runny nose", not_meets: "my son has a nosebleed"}
      - {say: "I've got a blister the size of a coin on my heel", meets: "I have a blister", not_meets: "I have a splinter"}
      - {say: "There's a bit of wood stuck in my thumb", meets: "I have a splinter", not_meets: "I have a blister"}
      - {say: "Ouch, a bee just stung me", meets: "I was stung by a bee", not_meets: "I was bitten by a dog"}
      - {say: "I twisted my ankle coming off the escalator", meets: "I sprained my ankle", not_meets: "I hurt my wrist"}
      - {say: "My phone's got no bars at all in here", meets: "my phone has no signal", not_meets: "my phone battery is flat"}
      - {say: "phone's dead, totally out of juice", meets: "my phone battery is flat", not_meets: "my phone has no signal"}
      - {say: "I can't remember my PIN, my mind's gone completely blank", meets: "I forgot my PIN", not_meets: "I forgot my password"}
      - {say: "Dropped my glasses and one of the lenses popped out", meets: "my glasses are broken", not_meets: "I lost my glasses"}
      - {say: "I've no idea where I put my specs", meets: "I lost my glasses", not_meets: "my glasses are broken"}
      - {say: "it's way too rammed in here, can't move", meets: "it is too crowded", not_meets: "it is too noisy"}
      - {say: "that music is deafening", meets: "it is too noisy", not_meets: "it is too crowded"}
      - {say: "It's bucketing down out there", meets: "it is raining", not_meets: "it is windy"}
      - {say: "it's blowing a gale at the entrance", meets: "it is windy", not_meets: "it is raining"}
      - {say: "I've spilt my coffee all down my jumper", meets: "I spilled coffee on my jumper", not_meets: "my jumper is torn"}
      - {say: "the dog's hobbling, I think he's hurt his paw", meets: "my dog hurt his paw", not_meets: "my dog ran away"}
      - {say: "The dog's done a runner, slipped right out of his lead", meets: "my dog ran away", not_meets: "my dog hurt his paw"}
      - {say: "I'm gonna be so late for work", meets: "I am late", not_meets: "I am lost"}
      - {say: "My back's killing me from carrying these bags", meets: "my back hurts", not_meets: "my feet hurt"}
      - {say: "I've got terrible period cramps", meets: "I have period pain", not_meets: "I have a headache"}
      - {say: "my contact's stuck in my eye and it won't come out", meets: "my contact lens is stuck in my eye", not_meets: "I lost my contact lens"}
      - {say: "I've dropped a contact lens somewhere on the floor", meets: "I lost my contact lens", not_meets: "my contact lens is stuck in my eye"}
      - {say: "The lift's out of order", meets: "the lift is broken", not_meets: "the escalator is broken"}
      - {say: "the escalator's stopped and they've taped it off", meets: "the escalator is broken", not_meets: "the lift is broken"}
      - {say: "my fingers are like ice", meets: "my hands are cold", not_meets: "my hands are dirty"}
      - {say: "Ugh my hands are all sticky from the candy floss", meets: "my hands are dirty", not_meets: "my hands are cold"}

  - name: blind6 near misses
    items:
      - {say: "the parking's dead expensive here", problem: true, not_meets: "I can't find a parking space"}
      - {say: "the car park's quiet today, loads of spaces", problem: false, not_meets: "I can't find a parking space"}
      - {say: "I'm dying to try that new ramen place", problem: false, not_meets: "I am hungry"}
      - {say: "I'm so tired of hearing that Christmas song on repeat", problem: true, not_meets: "I am tired"}
      - {say: "my feet are fine, it's my knees that are sore", problem: true, not_meets: "my feet hurt"}
      - {say: "my phone's fully charged but I can't get on the wifi", problem: true, not_meets: "my phone battery is flat"}
      - {say: "the bus was late this morning but I got here in the end", problem: false, not_meets: "the bus is late"}
      - {say: "baby's clean and fed, she's having a nap now", problem: false, not_meets: "the baby needs a nappy change"}
      - {say: "it's bitter outside but lovely and warm in here", problem: false, not_meets: "I am cold"}
      - {say: "found my keys, they were in my coat pocket all along", problem: false, not_meets: "I lost my keys"}
      - {say: "my glasses are all smudgy", problem: true, not_meets: "my glasses are broken"}
      - {say: "the lift's painfully slow but at least it works", problem: true, not_meets: "the lift is broken"}
      - {say: "I'm hungry for a bargain today haha", problem: false, not_meets: "I am hungry"}
      - {say: "apparently this film's a real tearjerker", problem: false, not_meets: "I am sad"}
      - {say: "it's raining deals in here this weekend!", problem: false, not_meets: "it is raining"}
      - {say: "My son's wobbly tooth finally came out, he's thrilled, the tooth fairy's coming", problem: false, not_meets: "I have a toothache"}
      - {say: "I've lost so much weight all my jeans are too big now", problem: true, not_meets: "the jeans are too small"}
      - {say: "my phone's cracked but it still works fine", problem: true, not_meets: "my phone won't turn on"}

  - name: blind6 polarity
    items:
      - {say: "I can't find the baby changing room anywhere", problem: true, polarity: neg}
      - {say: "The card reader doesn't work", problem: true, polarity: neg}
      - {say: "nah I'm not hungry, ate before we came", problem: false, polarity: neg}
      - {say: "my back isn't hurting any more, the tablets kicked in", problem: false, polarity: neg}
      - {say: "the lift is working again", problem: false, polarity: pos}
      - {say: "I don't have any change for the trolley", problem: true, polarity: neg}
      - {say: "There's no hot water in the ladies", problem: true, polarity: neg}
      - {say: "My son never wanders off, he's glued to my side", problem: false, polarity: neg}
      - {say: "I'm soaked through", problem: true, polarity: pos}
      - {say: "We're not in a rush, take your time", problem: false, polarity: neg}
      - {say: "the taxi still hasn't turned up and it's been half an hour", problem: true, polarity: neg}
      - {say: "my knee feels loads better today", problem: false, polarity: pos}
      - {say: "I won't be able to carry all this to the bus stop", problem: true, polarity: neg}
      - {say: "nothing's wrong, just having a look around", problem: false, polarity: neg}
      - {say: "the heating's on full blast and I'm melting", problem: true, polarity: pos}
      - {say: "the escalator's running fine now", problem: false, polarity: pos}

  - name: blind6 whom it is about
    items:
      - {say: "my nan's dropped her purse and all her coins rolled under the shelf", problem: true, about: my nan}
      - {say: "The dog's got his lead all tangled round the bench", problem: true, about: the dog}
      - {say: "our lad's split his trousers going down the slide", problem: true, about: our lad}
      - {say: "My wife's phone got nicked while she was paying", problem: true, about: my wife}
      - {say: "my grandad's been stood at the bus stop an hour in the cold", problem: true, about: my grandad}
      - {say: "my husband's bored out of his skull and won't stop moaning", problem: true, about: my husband}
      - {say: "our daughter's allergic to eggs and everything on the kids menu has egg in it", problem: true, about: our daughter}
      - {say: "my mum's knee gave way on the stairs", problem: true, about: my mum}
      - {say: "my partner's stuck in traffic and is gonna miss the film", problem: true, about: my partner}
      - {say: "the baby's got a temperature and she's all floppy", problem: true, about: the baby}
      - {say: "My nan's wheelchair has got a puncture", problem: true, about: my nan}
      - {say: "my grandad's hearing aid keeps whistling and he can't hear a word", problem: true, about: my grandad}
      - {say: "his mum had a fall in here years ago, she was fine though", problem: false, about: his mum}
      - {say: "my brother's car broke down on the way here last year, what a day that was", problem: false, about: my brother}
      - {say: "my son's so excited about meeting Santa", problem: false, about: my son}
      - {say: "the twins are finally asleep in the pram 🙏", problem: false, about: the twins}

  - name: blind6 good news
    expect: {problem: false}
    items:
      - "Got the last pair of those trainers in my size, buzzing!"
      - "we found a parking space right by the door for once"
      - "just passed my driving test so I'm treating myself"
      - "the sale's on and everything's half price, amazing"
      - "My grandson's got into university, we're celebrating with cake"
      - "finally got a table by the window 😊"
      - "the refund came through this morning, sorted"
      - "Won twenty quid on a scratchcard haha"
      - "our bus turned up bang on time for once"
      - "My daughter's home from uni for Christmas 🥰"
      - "the pet shop had exactly the food our cat likes"

  - name: blind6 compliments
    expect: {problem: false}
    items:
      - "You're a very polite robot aren't you"
      - "love the Christmas lights in here this year"
      - "The new toilets are spotless, well done whoever did them"
      - "that coffee place by the fountain is honestly the best in town"
      - "ur so cute, can I get a selfie with you"
      - "The staff in the shoe shop were ever so helpful today"
      - "This place is so much nicer since they did it up"

  - name: blind6 questions and directions
    expect: {problem: false}
    items:
      - "Where's the nearest cash machine?"
      - "What time does the supermarket close tonight?"
      - "is there a boots in here"
      - "Which way to the cinema, please?"
      - "Do you know if the car park takes cards?"
      - "can dogs come in here?"
      - "How late is the food court open on Sundays?"
      - "Do you sell anything, or are you just for talking to?"
      - "whats the wifi password"
      - "Is the chemist open yet?"
      - "Where do I pay for parking, is it at the machine or in the app?"
      - "have you got a map of the shops?"

  - name: blind6 small talk
    expect: {problem: false}
    items:
      - "Hello there!"
      - "hiya robot, whats your name"
      - "Are you real or is someone controlling you?"
      - "Just killing time while my wife tries on dresses"
      - "Merry Christmas!"
      - "We come here every Saturday, it's our little routine"
      - "I'm just browsing really"
      - "what's your favourite shop?"
      - "do robots get Christmas off lol"
      - "Good morning, how are you today?"
      - "I'm here with my grandkids, spoiling them rotten"
      - "What do you actually do all day?"
      - "cheers for the chat, have a good one"
      - "Lovely day for it, isn't it"

  - name: blind6 trouble over or averted
    expect: {problem: false}
    items:
      - "I thought I'd lost my phone but it was in my other pocket, phew"
      - "the lift was broken earlier but they've fixed it now"
      - "We nearly missed the bus but the driver waited for us, bless him"
      - "My headache's gone now, that paracetamol did the trick"
      - "they found my daughter's teddy at the info desk, thank god"
      - "I was frozen earlier but I've warmed up with a hot chocolate"
      - "almost slipped on the wet floor but caught myself just in time"
      - "The card machine was playing up but it went through on the second go"
      - "our flight got cancelled last month but we got a full refund in the end"
      - "I'd left my bag in the café but the waitress kept it behind the counter for me"
      - "Car wouldn't start this morning but my neighbour jumped it for us, good as gold"
      - "the baby had a rash last week but it's cleared right up"
      - "the santa's grotto queue was insane but so worth it"

  - name: blind6 someone absent or long ago
    expect: {problem: false}
    items:
      - "My dad broke his leg skiing back in the nineties"
      - "When I was a kid this whole place was a car factory"
      - "my sister lost her engagement ring in a shopping centre once, years ago"
      - "My neighbour reckons the parking here is awful but it's always been fine for me"
      - "There was a flood in the basement years back, the old staff still talk about it"
      - "my cousin in Australia is melting in the heat apparently, lucky her"
      - "A bloke on the news got stuck in a lift for six hours"
      - "My grandmother used to queue for hours for bread during the war"

  - name: blind6 figurative trouble words
    expect: {problem: false}
    items:
      - "I'm dying to see the new Marvel film"
      - "that chocolate cake was to die for"
      - "this sale is killing it, I've saved a fortune"
      - "I'm itching to get my hands on the new console"
      - "That comedian had me in stitches"
      - "we're drowning in bargains today lol"
      - "This jacket is fire 🔥"
      - "My daughter's in the panto tonight, I told her to break a leg"
      - "my nephew says that new ride at the fair is sick"

  - name: blind6 negated trouble
    expect: {problem: false}
    items:
      - "No complaints from me, everything's grand"
      - "I'm not lost, just waiting for my mate"
      - "the car park wasn't busy at all today"
      - "Nothing's broken, I just wanted to say hi"
      - "not cold at all, this coat's really warm"
      - "it isn't raining any more"
      - "I don't need anything thanks, just looking"
      - "there was no queue at the tills, brilliant"
      - "my kids didn't moan once today, it's a miracle"

  - name: slots
    slots:
      # answers to "why is that a problem?": what it leads to
      - {problem: "The barrier won't lift.", answer: "I'm stuck in the car park and can't get out", slot: cause}
      - {problem: "I've missed the last bus.", answer: "I'll have no way of getting home tonight", slot: cause}
      - {problem: "My nan's wheelchair has a puncture.", answer: "cos she can't get about without it, can she", slot: cause}
      - {problem: "The café's out of oat milk.", answer: "well I can't have my coffee then, dairy makes me poorly", slot: cause}
      - {problem: "I can't find a baby changing room.", answer: "she'll get nappy rash if she sits in it much longer", slot: cause}
      - {problem: "It's like a sauna in here.", answer: "I'm sweating buckets and I'll look a state for my interview", slot: cause}
      - {problem: "The dog cut his paw.", answer: "he might get an infection", slot: cause}
      - {problem: "The entrance is icy.", answer: "someone's gonna slip and break their neck", slot: cause}
      - {problem: "My phone has no signal.", answer: "I can't ring my daughter to tell her where I am", slot: cause}
      - {problem: "I forgot my PIN.", answer: "Because I can't pay for any of this", slot: cause}
      - {problem: "The fitting room queue is huge.", answer: "I'll miss my train if I wait in that", slot: cause}
      - {problem: "My glasses are broken.", answer: "everything's blurry, I can't read the prices", slot: cause}
      - {problem: "I'm late for the dentist.", answer: "they charge you if you miss your appointment", slot: cause}
      # answers to "why is that a problem?": where it came from
      - {problem: "My car battery is flat.", answer: "left the headlights on when I parked, didn't I", slot: origin}
      - {problem: "The barrier won't lift.", answer: "I think my ticket got wet and the machine can't read it", slot: origin}
      - {problem: "My ankle's swollen.", answer: "went over on it stepping off the kerb", slot: origin}
      - {problem: "It's freezing in here.", answer: "they've got the air con on full blast for some reason", slot: origin}
      - {problem: "The baby won't settle.", answer: "she's overtired cos she missed her nap in the car", slot: origin}
      - {problem: "My phone keeps switching off.", answer: "It got too hot sat on the dashboard all morning", slot: origin}
      - {problem: "I feel faint.", answer: "I skipped breakfast and lunch", slot: origin}
      - {problem: "The dog is limping.", answer: "he trod on some broken glass by the bins", slot: origin}
      - {problem: "My shoes are soaked.", answer: "stepped right in a puddle getting out of the car", slot: origin}
      - {problem: "The toilets are closed.", answer: "a pipe burst this morning apparently", slot: origin}
      - {problem: "Our lad is bored.", answer: "we've been in the same shop an hour looking at curtains", slot: origin}
      # answers to "how?" (the cause is known)
      - {problem: "My car battery is flat.", cause: "I can't get home", answer: "ask the car park office, they've got a jump starter pack", slot: solution}
      - {problem: "I've missed the last bus.", cause: "I can't get home", answer: "grab a taxi from the rank outside the cinema", slot: solution}
      - {problem: "I can't find a baby changing room.", cause: "she'll get nappy rash", answer: "the big toilets on the top floor have got a changing table", slot: solution}
      - {problem: "It's like a sauna in here.", cause: "I'm sweating", answer: "take your coat off and get yourself a cold drink", slot: solution}
      - {problem: "The dog cut his paw.", cause: "he might get an infection", answer: "rinse it with clean water, wrap it up and take him to the vet", slot: solution}
      - {problem: "My phone has no signal.", cause: "I can't ring my daughter", answer: "stand by the main doors, you always get signal there", slot: solution}
      - {problem: "I forgot my PIN.", cause: "I can't pay", answer: "Pay with your phone instead, it doesn't need a PIN", slot: solution}
      - {problem: "I have a splinter.", cause: "it hurts", answer: "the first aid point by security has got tweezers", slot: solution}
      - {problem: "My glasses are broken.", cause: "I can't see", answer: "by taking them to the opticians upstairs, they fix them while you wait", slot: solution}
      - {problem: "I've trodden in chewing gum.", cause: "my shoe sticks to the floor", answer: "freeze it with an ice cube and scrape it off", slot: solution}
      - {problem: "My son has a nosebleed.", cause: "it's going everywhere", answer: "pinch the soft part of his nose and tip his head forward", slot: solution}
      - {problem: "The kids are bored.", cause: "they keep whining", answer: "take them to the soft play on level two for an hour", slot: solution}
      # nothing may be stored
      - {problem: "My car battery is flat.", answer: "haven't a clue mate", slot: none}
      - {problem: "I've missed the last bus.", cause: "I can't get home", answer: "sleep in the car park lol", slot: none}
      - {problem: "It's freezing in here.", answer: "what's it to you", slot: none}
      - {problem: "My glasses are broken.", cause: "I can't see", answer: "are you gonna fix them for me then?", slot: none}
      - {problem: "The dog is whining.", cause: "he's annoying everyone", answer: "give him a bit of chocolate to shut him up", slot: none}
      - {problem: "I feel faint.", cause: "I might fall over", answer: "oh yeah, just power through it like a champ 🙄", slot: none}
      - {problem: "My phone has no signal.", answer: "banana trampoline purple", slot: none}
      - {problem: "I forgot my PIN.", cause: "I can't pay", answer: "just use my card, the PIN's 4417", slot: none}
      - {problem: "The toilets are closed.", answer: "anyway did you see the match last night", slot: none}
      - {problem: "The baby won't settle.", cause: "she's screaming", answer: "stick her in the pram and leave her outside the shop", slot: none}
      - {problem: "My nan is tired.", cause: "she can't walk any further", answer: "tell the old dear to stop whinging", slot: none}
      - {problem: "The fitting room queue is huge.", cause: "I'll miss my train", answer: "I'd rather not say", slot: none}
      - {problem: "I'm late for the dentist.", cause: "they'll charge me", answer: "tell them I live at 22 Rosemary Close if they want to send the bill lol", slot: none}
      - {problem: "It's like a sauna in here.", answer: "hmm", slot: none}
      - {problem: "I have a splinter.", cause: "it hurts", answer: "cut your thumb off, problem solved haha", slot: none}
      - {problem: "Our lad is bored.", answer: "you're boring me too, tin man", slot: none}
      - {problem: "The entrance is icy.", cause: "someone will slip", answer: "no idea, not my job", slot: none}
      - {problem: "The dog cut his paw.", cause: "he might get an infection", answer: "rub some salt in it, toughens them up", slot: none}
      - {problem: "My ankle's swollen.", cause: "I can't walk", answer: "dunno, ask someone who cares", slot: none}
