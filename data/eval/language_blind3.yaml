# Blind language evaluation set no. 3, written without reading the robot's code or its lexicons.
# Same format as data/eval/language.yaml: sections give defaults for their items; an item is a
# string or a mapping with say / problem / meets / not_meets / polarity / about. Slot tests are in
# the section `slots` (problem, optional cause, answer, slot: cause | origin | solution | none).
# Category numbers used here (my own grouping): 1 = states a problem, 2 = states no problem,
# 3 = concept identity, 4 = polarity and person.
sections:
  - name: b3 mishaps
    category: 1
    expect: {problem: true}
    items:
      - I've dropped my sunglasses down the escalator.
      - Oh no, I left my shopping bags on the bus.
      - I just snapped the strap on my sandal.
      - Ugh, I've spilled smoothie all down my dress.
      - I've locked my keys in the car again.
      - I've lost my parking ticket.
      - i lost my earbud somewhere near the fountain
      - I've cracked my phone screen.
      - Someone's nicked my scooter from outside.
      - I left my card in the cash machine.
      - I bumped my head on that sign.
      - I shut my finger in the car door.
      - I've burnt my hand on my coffee cup.
      - I've torn my jeans on that bench.
      - I dropped my contact lens.
      - We got off at the wrong stop.
      - I missed the shuttle bus to the park and ride.
      - I've put diesel in my petrol car.
      - The wheel has come off my pushchair.
      - I've lost one of my gloves.

  - name: b3 wrong states and failures
    category: 1
    expect: {problem: true}
    items:
      - The lift's broken again.
      - The escalator isn't working.
      - The card machine keeps declining my card.
      - My phone won't turn on.
      - The hand dryer in the gents doesn't work.
      - The ticket machine in the car park is out of order.
      - My car won't start.
      - The wifi here is rubbish, it keeps dropping out.
      - The baby changing room is locked.
      - The cash point has run out of money.
      - The automatic door is stuck shut.
      - The toilet's flooded.
      - My zip is stuck.
      - The app won't load my loyalty points.
      - The vending machine took my money and didn't give me anything.
      - There's no hot water in the toilets.
      - My hearing aid keeps whistling.

  - name: b3 lacks
    category: 1
    expect: {problem: true}
    items:
      - I've got no cash on me.
      - I'm starving.
      - I'm absolutely parched.
      - I've run out of nappies.
      - I haven't got a pound coin for the trolley.
      - My phone's on 2 percent.
      - There's nowhere to sit.
      - I've got no signal in here.
      - I'm out of data.
      - I've got no change for the parking.
      - We didn't bring the buggy and my son is shattered.
      - I can't find a single free parking space.

  - name: b3 health and body
    category: 1
    expect: {problem: true}
    items:
      - I feel sick.
      - I've got a splitting headache.
      - My feet are killing me.
      - I think I'm getting a migraine.
      - I feel really dizzy.
      - My back is aching from carrying all these bags.
      - I've got a nosebleed.
      - I've been stung by a wasp.
      - My hay fever is terrible today.
      - I've got a blister on my heel.
      - I'm so tired I could fall asleep standing up.
      - I really need the toilet.
      - It's boiling in here.
      - I'm freezing in this air con.

  - name: b3 companions
    category: 1
    expect: {problem: true}
    items:
      - {say: "My wife's lost her purse.", about: my wife}
      - {say: "Our little one's got a temperature.", about: our little one}
      - {say: "My mate has locked himself out of his car.", about: my mate}
      - {say: "My nan can't manage the escalator.", about: my nan}
      - {say: "My husband feels faint.", about: my husband}
      - {say: "My son's been sick in the car.", about: my son}
      - {say: "My daughter has lost her shoe in the soft play.", about: my daughter}
      - {say: "Our dog's cut his paw on some glass.", about: our dog}
      - {say: "My grandad can't find his hearing aid.", about: my grandad}
      - {say: "The twins are starving.", about: the twins}
      - {say: "My girlfriend's phone has died.", about: my girlfriend}
      - {say: "My boy's got his head stuck in the railings!", about: my boy}
      - {say: "My mum can't walk very far.", about: my mum}
      - {say: "Our baby won't stop crying.", about: our baby}
      - {say: "My friend twisted her ankle on the stairs.", about: my friend}
      - {say: "My kid needs the loo right now.", about: my kid}

  - name: b3 informal, typos, interjections, emoji
    category: 1
    expect: {problem: true}
    items:
      - Oh no, my cars been clamped!
      - "Ugh my phones dead 😩"
      - cant find my car anywhere
      - Argh, I've missed the last bus home.
      - omg i left my purse in the changing room
      - Bloody hell, someone's scratched my car.
      - Oh crap, I forgot my mums birthday present and the shops shut in ten minutes
      - "Nooo the cinema's sold out 😭"
      - Dang, the ATM ate my card.
      - "Gah, my ice cream fell on the floor 🍦"
      - ugh im soaked, its chucking it down out there
      - Shoot, I left the baby's bottle at home.
      - My trolley's got a wonky wheel and it keeps pulling left lol
      - "I'm lost, where even am I 😅"
      - Oh for goodness sake, the lift's stuck between floors.
      - Yikes, my card got declined.
      - Crikey, I've lost my little girl!
      - Sorry, my pushchair won't fit through the door.
      - Help! I've cut my hand.
      - oh no my glasses have snapped in half
      - My kid's diaper leaked all over the stroller.
      - I can't find my cell phone.
      - Shoot, we're almost out of gas.
      - The restroom is out of toilet paper.
      - My car's been towed, what the heck
      - Awww man, I locked my keys in the truck

  - name: b3 no problem - slang praise and figures of speech
    category: 2
    expect: {problem: false}
    items:
      - This place is sick!
      - "These trainers are fire 🔥"
      - That burger was killer.
      - The new food court is mad good.
      - The sale is crazy good.
      - This shop is wicked.
      - This ice cream is to die for.
      - I'm dying to see that film.
      - I'm dying to try the new ramen place.
      - I'm dead excited about the fireworks tonight.
      - That film was insane!
      - The kids are having the time of their lives.
      - The queue moved really fast, nice one.
      - Just killing time till my train.
      - I'm so hungry for a bargain today, haha.
      - These prices are a steal.
      - This mall is awesome!
      - Dude, these sneakers are sick.
      - Have a good one!

  - name: b3 no problem - problem over or never there
    category: 2
    expect: {problem: false}
    items:
      - No worries, I've found it.
      - Never mind, my husband's got the keys.
      - Panic over, the little one was hiding behind the rail.
      - It's fine, the lift is working again.
      - My phone's fully charged now, cheers.
      - I had a headache earlier but it's gone now.
      - Found my car, it was on level 3 all along lol
      - I was freezing but I'm warm now.
      - The card machine's working again.
      - My sister in Leeds had the flu last month.
      - I'm just browsing.
      - My wife is trying on dresses.
      - I've come to buy a birthday present for my nan.
      - We're meeting friends for lunch.
      - My son loves your lights.
      - I bought a new coat and it's lovely and warm.
      - The kids are fast asleep in the buggy.

  - name: b3 no problem - time
    category: 2
    expect: {problem: false}
    items:
      - I've got loads of time.
      - No rush, the film doesn't start till eight.
      - We're in no hurry.
      - I'm early for once!

  - name: b3 no problem - greetings, thanks, goodbyes
    category: 2
    expect: {problem: false}
    items:
      - Hello!
      - Hiya, you alright?
      - "Good morning robot 🙂"
      - Hey there, what's your name?
      - Thanks a lot!
      - Cheers mate.
      - Thank you so much, that's really helpful.
      - Bye for now!
      - See ya later.
      - Take care, bye.

  - name: b3 no problem - questions
    category: 2
    expect: {problem: false}
    items:
      - What time does the mall close today?
      - Is the cinema open on Sundays?
      - Where's the nearest coffee shop?
      - Do you know if Primark is on this floor?
      - What time do the shops open tomorrow?
      - Which floor is the food court on?
      - Can I pay by card at the car park?

  - name: b3 no problem - weather
    category: 2
    expect: {problem: false}
    items:
      - It's a lovely day out there.
      - "The weather's gorgeous today ☀️"
      - It's nice and warm in here.
      - Looks like the rain has stopped.
      - Sunny again, finally!

  - name: b3 concept identity
    category: 3
    expect: {problem: true}
    items:
      - {say: "I'm famished.", meets: hungry, not_meets: thirsty}
      - {say: "I'm gasping for a drink.", meets: thirsty, not_meets: hungry}
      - {say: "It's roasting in here.", meets: too hot, not_meets: freezing}
      - {say: "I'm chilled to the bone.", meets: freezing, not_meets: too hot}
      - {say: "My mobile's out of battery.", meets: my phone is dead, not_meets: I lost my phone}
      - {say: "I can't find my mobile anywhere.", meets: I lost my phone, not_meets: my phone is dead}
      - {say: "The elevator is out of order.", meets: the lift is broken, not_meets: the escalator is broken}
      - {say: "The escalator has stopped moving.", meets: the escalator is broken, not_meets: the lift is broken}
      - {say: "My head is pounding.", meets: I have a headache, not_meets: I have a stomach ache}
      - {say: "My tummy hurts.", meets: I have a stomach ache, not_meets: I have a headache}
      - {say: "The ATM kept my card.", meets: the cash machine swallowed my card, not_meets: I lost my card}
      - {say: "I've mislaid my car keys.", meets: I lost my keys, not_meets: I lost my wallet}
      - {say: "Someone's pinched my purse.", meets: my purse was stolen, not_meets: I forgot my purse}
      - {say: "I've left my purse at home.", meets: I forgot my purse, not_meets: my purse was stolen}
      - {say: "I'm knackered.", meets: tired, not_meets: bored}
      - {say: "It's chucking it down.", meets: it is raining, not_meets: it is windy}
      - {say: "The loos are out of order.", meets: the toilets are broken, not_meets: the toilets are dirty}
      - {say: "The toilets are filthy.", meets: the toilets are dirty, not_meets: the toilets are broken}
      - {say: "My little boy has gone missing.", meets: I can't find my son, not_meets: my son is hurt}
      - {say: "My feet are sore.", meets: my feet hurt, not_meets: my head hurts}
      - {say: "We missed the bus.", meets: I missed the bus, not_meets: I missed the train}
      - {say: "I've run out of cash.", meets: I have no money, not_meets: I lost my wallet}
      - {say: "There are no parking spaces left.", meets: the car park is full, not_meets: I lost my parking ticket}
      - {say: "It's way too loud in here.", meets: it is noisy, not_meets: it is crowded}
      - {say: "It's rammed in here.", meets: it is crowded, not_meets: it is noisy}

  - name: b3 polarity
    category: 4
    items:
      - {say: "My card isn't working.", polarity: neg, problem: true}
      - {say: "My card is working now.", polarity: pos, problem: false}
      - {say: "I can't find the exit.", polarity: neg, problem: true}
      - {say: "I found the exit, thanks.", polarity: pos, problem: false}
      - {say: "The lift doesn't go to the top floor.", polarity: neg, problem: true}
      - {say: "I don't have my glasses with me.", polarity: neg, problem: true}
      - {say: "I'm not cold any more.", polarity: neg, problem: false}
      - {say: "I'm not hungry, thanks.", polarity: neg, problem: false}
      - {say: "I'm cold.", polarity: pos, problem: true}
      - {say: "The baby hasn't eaten since breakfast.", polarity: neg, problem: true}
      - {say: "My phone never holds its charge.", polarity: neg, problem: true}
      - {say: "I haven't lost anything, I'm just looking.", polarity: neg, problem: false}
      - {say: "Nothing's wrong, I'm just waiting for my wife.", polarity: neg, problem: false}
      - {say: "The toilets are open.", polarity: pos, problem: false}
      - {say: "The toilets aren't open yet.", polarity: neg, problem: true}
      - {say: "My son isn't feeling well.", polarity: neg, about: my son, problem: true}

  - name: b3 person
    category: 4
    expect: {problem: true}
    items:
      - {say: "My husband can't hear a thing in here.", about: my husband}
      - {say: "Our little one has dropped her dummy down the drain.", about: our little one}
      - {say: "My mate's lost his wallet.", about: my mate}
      - {say: "My nan needs a sit down.", about: my nan}
      - {say: "My wife's hay fever is really bad today.", about: my wife}
      - {say: "The kids can't reach the sink in the toilets.", about: the kids}
      - {say: "My dad's wheelchair won't fit in the lift.", about: my dad}
      - {say: "Our puppy is shivering.", about: our puppy}
      - "I've lost my nan!"
      - "I can't push my nan's wheelchair up this ramp on my own."

  - name: b3 slots
    slots:
      # answers to "why is that a problem?" (only the problem said before)
      - {problem: "My phone's dead.", answer: "I can't ring my wife to pick me up.", slot: cause}
      - {problem: "My phone's dead.", answer: "I forgot to charge it last night.", slot: origin}
      - {problem: "My phone's dead.", answer: "Charge it.", slot: solution}
      - {problem: "My phone's dead.", answer: "Is there a Costa on this floor?", slot: none}
      - {problem: "I've lost my parking ticket.", answer: "They won't let me out of the car park.", slot: cause}
      - {problem: "I've lost my parking ticket.", answer: "It must have fallen out of my pocket.", slot: origin}
      - {problem: "The lift is broken.", answer: "My mum won't be able to get upstairs.", slot: cause}
      - {problem: "The lift is broken.", answer: "Some kids jammed the doors this morning.", slot: origin}
      - {problem: "I'm starving.", answer: "ill get a headache if i dont eat", slot: cause}
      - {problem: "I'm starving.", answer: "I skipped breakfast.", slot: origin}
      - {problem: "I'm starving.", answer: "Lovely weather today, isn't it?", slot: none}
      - {problem: "It's pouring with rain.", answer: "We'll get drenched walking to the car.", slot: cause}
      - {problem: "It's pouring with rain.", answer: "Buy an umbrella.", slot: solution}
      - {problem: "My son's got a nosebleed.", answer: "He'll get blood all over his new top.", slot: cause}
      - {problem: "My feet are killing me.", answer: "Because these new heels are too tight.", slot: origin}
      - {problem: "My feet are killing me.", answer: "I won't be able to walk back to the station.", slot: cause}
      - {problem: "The queue for the tills is huge.", answer: "Well, I'll miss my bus.", slot: cause}
      - {problem: "The queue for the tills is huge.", answer: "erm dunno really", slot: none}
      # answers to "how can it be solved?" (problem and cause said before)
      - {problem: "My phone's dead.", cause: "I can't call my wife.", answer: "By charging it at the lockers by the food court.", slot: solution}
      - {problem: "My phone's dead.", cause: "I can't call my wife.", answer: "I'll be stuck here all day.", slot: cause}
      - {problem: "I've lost my parking ticket.", cause: "I can't get out of the car park.", answer: "Ask at the information desk for a new one.", slot: solution}
      - {problem: "I've lost my parking ticket.", cause: "I can't get out of the car park.", answer: "I think I dropped it near the lifts.", slot: origin}
      - {problem: "I'm starving.", cause: "I'll get a headache.", answer: "grab a sandwich from the deli", slot: solution}
      - {problem: "I'm starving.", cause: "I'll get a headache.", answer: "What time is it?", slot: none}
      - {problem: "It's pouring with rain.", cause: "We'll get soaked.", answer: "Wear a raincoat.", slot: solution}
      - {problem: "It's pouring with rain.", cause: "We'll get soaked.", answer: "Thanks for asking, you're a lovely robot.", slot: none}
      - {problem: "The lift is broken.", cause: "My mum can't get upstairs.", answer: "Use the other lift by the car park entrance.", slot: solution}
      - {problem: "My son's got a nosebleed.", cause: "He'll get blood on his top.", answer: "Pinch his nose and tilt his head forward.", slot: solution}
      - {problem: "The hand dryer doesn't work.", cause: "My hands are still wet.", answer: "Use the paper towels.", slot: solution}
      - {problem: "The baby won't stop crying.", cause: "It's upsetting everyone on the bus.", answer: "Because she's teething.", slot: origin}
