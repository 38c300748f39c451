# Held-out part of the language evaluation set (same format as language.yaml). Written after the
# analyser was tuned on language.yaml, and not tuned on: its numbers are the honest ones.
sections:
  - name: mishaps and wrong states (held out)
    category: 1
    expect: {problem: true}
    items:
      - I've left my coat on the train.
      - My little one has wet herself.
      - I've smashed my phone screen.
      - My granddad has fallen over.
      - We've lost our way.
      - I've spilled gravy on my dress.
      - The ticket machine ate my card.
      - My trolley has a wobbly wheel.
      - The escalator has stopped.
      - The heating isn't working.
      - My parking ticket has expired.
      - The toilets are out of order again.
      - My battery's run out.
      - The card reader is broken again.
      - I've got a flat tyre.
      - My glasses have steamed up.
      - The café has run out of sandwiches.
      - My son has been sick on the floor.
      - I burned my hand on the coffee.
      - I've lost my daughter.
      - The cash point swallowed my card.
      - My umbrella broke in the wind.
      - I sprained my wrist.
      - The lift got stuck between floors.
      - The bin is overflowing.
  - name: states and inability (held out)
    category: 1
    expect: {problem: true}
    items:
      - I'm gasping for a drink.
      - I'm dying of thirst.
      - I'm completely soaked through.
      - I feel a bit faint.
      - My head is pounding.
      - I've got a stomach ache.
      - I'm frozen to the bone.
      - I'm roasting in this jacket.
      - My ears are ringing from the music.
      - I'm absolutely shattered.
      - I'm so fed up.
      - My legs are aching.
      - I'm really sleepy.
      - My tooth hurts.
      - It's really stuffy in here.
      - I can't breathe in this crowd.
      - I can't find a seat anywhere.
      - I can't get a signal.
      - My husband can't find his glasses.
      - The kids won't stop fighting.
      - I can't carry all these bags.
      - I haven't got any change for the parking.
      - There's nowhere to sit.
      - There aren't any trolleys left.
      - I couldn't find a parking space.
      - oh no its pouring
      - My feet are soaking wet.
      - I'm really cold.
      - I'm sooo bored
      - My back is killing me.
  - name: unrelated (held out)
    category: 1
    expect: {problem: false}
    items:
      - The Christmas lights look amazing.
      - My daughter wants a puppy.
      - We're here for the sales.
      - I've just had a lovely lunch.
      - The coffee here is really good.
      - I'm waiting for my friend.
      - My son loves the fountain.
      - I'm buying a present for my wife.
      - The new bookshop is great.
      - I come here every Saturday.
      - I like the music in here.
      - We parked on level two.
      - I found a great pair of shoes.
      - My husband is in the toilets.
      - The weather's been lovely this week.
      - I'm not tired at all.
      - I've got plenty of time.
      - The lift is fast.
      - I've already eaten.
      - My phone is fully charged.
      - We won the raffle!
      - It stopped raining.
      - I'm heading to the food court.
      - I've got my umbrella with me.
      - My coat is warm enough.
      - I'm looking for the shoe shop.
      - We're going to the cinema tonight.
      - The staff here are really friendly.
      - I've finished my shopping.
      - My kids are at their gran's.
      - The car park was empty this morning.
      - I just bought a new umbrella.
      - I love winter.
      - It's a bit quiet today.
      - I'm meeting my mum at three.
      - I won a prize.
      - The shop has a sale on.
      - I'm so happy today.
      - Lovely weather for ducks!
      - My baby is asleep.
  - name: same concept (held out)
    category: 2
    items:
      - {say: "My daughter is freezing.", meets: "I am freezing.", about: "my daughter", problem: true}
      - {say: "My dad is starving.", meets: "I'm hungry.", about: "my dad", problem: true}
      - {say: "My wife feels sick.", meets: "I feel sick.", about: "my wife", problem: true}
      - {say: "I feel so tired.", meets: "I am tired.", problem: true}
      - {say: "I've got a horrible cold.", meets: "I have a cold.", problem: true}
      - {say: "I'm a bit chilly.", meets: "I am cold.", problem: true}
      - {say: "I've mislaid my purse.", meets: "I lost my purse.", problem: true}
      - {say: "I'm really hungry.", meets: "I am hungry.", problem: true}
      - {say: "I am becoming cold.", meets: "I am getting cold.", problem: true}
      - {say: "It's raining cats and dogs.", meets: "It is raining.", problem: true}
      - {say: "I'm thirsty.", not_meets: "I'm hungry.", problem: true}
      - {say: "My phone is broken.", not_meets: "My phone is dead.", problem: true}
      - {say: "I can't find my husband.", meets: "I can't find my husband!", problem: true, polarity: neg}
      - {say: "We are hungry.", meets: "I am hungry.", problem: true}
      - {say: "Our kids are tired.", meets: "I'm tired.", about: "our kids", problem: true}
  - name: negation (held out)
    category: 4
    items:
      - {say: "I won't get home in time.", polarity: neg, problem: true}
      - {say: "I'm not wet.", polarity: neg, problem: false}
      - {say: "We aren't lost.", polarity: neg, problem: false}
      - {say: "My phone won't turn on.", polarity: neg, problem: true}
      - {say: "It's not snowing.", polarity: neg, problem: false}
      - {say: "I can't get home.", polarity: neg, problem: true}
      - {say: "I won't be late.", polarity: neg, problem: false}
      - {say: "I don't feel well.", polarity: neg, problem: true}
  - name: robustness (held out)
    category: 8
    items:
      - {say: "ive got a headache", meets: "I've got a headache.", problem: true}
      - {say: "i cant find my son", meets: "I can't find my son.", problem: true, polarity: neg}
      - {say: "its freezing 🥶🥶", meets: "It is freezing.", problem: true}
      - {say: "I'm hungery", meets: "I'm hungry.", problem: true}
      - {say: "I'm thristy", meets: "I'm thirsty.", problem: true}
      - {say: "my phones dead", problem: true}
      - {say: "I'm sooo tired lol", problem: true}
      - {say: "I LOST MY KEYS", meets: "I lost my keys.", problem: true}
  - name: slots (held out)
    category: 5
    slots:
      - {problem: "I'm tired.", answer: "By sitting down.", slot: none}
      - {problem: "I'm tired.", answer: "I'll fall asleep standing up.", slot: cause}
      - {problem: "I'm thirsty.", answer: "Have a glass of water.", slot: none}
      - {problem: "I'm thirsty.", answer: "I'll get a headache.", slot: cause}
      - {problem: "I lost my keys.", answer: "I can't get into my flat.", slot: cause}
      - {problem: "I lost my keys.", answer: "Ask at the information desk.", slot: none}
      - {problem: "I'm tired.", cause: "I'll fall asleep.", answer: "My brother works here.", slot: none}
      - {problem: "I'm tired.", cause: "I'll fall asleep.", answer: "Sit on a bench.", slot: solution}
      - {problem: "I'm thirsty.", cause: "I'll get a headache.", answer: "A bottle of water.", slot: solution}
      - {problem: "I'm thirsty.", cause: "I'll get a headache.", answer: "The café was closed yesterday.", slot: none}
      - {problem: "I lost my keys.", cause: "I can't get into my flat.", answer: "Call a locksmith.", slot: solution}
      - {problem: "I lost my keys.", cause: "I can't get into my flat.", answer: "My neighbour has a dog.", slot: none}
      - {problem: "It's raining.", cause: "I'll get wet.", answer: "I hate umbrellas.", slot: none}
      - {problem: "It's raining.", cause: "I'll get wet.", answer: "Wait inside until it stops.", slot: solution}
