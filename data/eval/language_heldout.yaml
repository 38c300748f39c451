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
  - name: problems (old blind, seen)
    category: 1
    expect: {problem: true}
    items:
      - My youngest has been stung by a wasp.
      - I've dropped my earring down the escalator.
      - Our pushchair has a puncture.
      - My contact lens fell out.
      - I think I've been overcharged.
      - The automatic doors won't open.
      - My coffee's gone cold.
      - I've got blisters from these new shoes.
      - The queue is massive.
      - My husband's wandered off again.
      - I'm absolutely boiling.
      - There's water leaking from the ceiling.
      - I can't find the baby changing room.
      - My card got stuck in the machine.
      - I've lost track of my friends.
      - The Wi-Fi isn't working.
      - I'm sopping wet.
      - My nose won't stop running.
      - I've run out of battery.
      - Oh no, the car park's locked.
      - My sandwich is stale.
      - I feel really rough today.
      - I've hurt my back lifting the shopping.
      - We've missed the start of the film.
      - The toilet's blocked.
      - My mum's feeling faint.
      - I'm parched.
      - It's bucketing down.
      - My phone screen's cracked.
      - I can't stop sneezing.
  - name: no problem (old blind, seen)
    category: 1
    expect: {problem: false}
    items:
      - We're having a lovely afternoon.
      - The escalator is working fine now.
      - My son got a new bike for his birthday.
      - I just picked up my glasses.
      - This café does great cake.
      - I'm off to the library.
      - We found a parking space straight away.
      - My wife is buying shoes.
      - It's warm and sunny.
      - I'm not in a hurry.
      - The queue was short today.
      - I'm happy with my new coat.
      - My phone is working again.
      - The kids are playing nicely.
      - I've had my lunch already.
      - The music in here is lovely.
      - I got a bargain.
      - Thanks for your help earlier.
      - I'll see you next week.
      - My husband likes the rain.
  - name: concept and person (old blind, seen)
    category: 2
    items:
      - {say: "My sister is freezing cold.", meets: "I'm freezing.", about: "my sister", problem: true}
      - {say: "My boy's starving.", meets: "I'm hungry.", problem: true}
      - {say: "We're shattered.", meets: "I'm tired.", problem: true}
      - {say: "I've misplaced my car keys.", meets: "I lost my car keys.", problem: true}
      - {say: "I can't find my car keys anywhere.", meets: "I can't find my car keys.", problem: true, polarity: neg}
      - {say: "I've got a rotten cold.", meets: "I have a cold.", problem: true}
  - name: slots (old blind, seen)
    category: 5
    slots:
      - {problem: "My coffee's gone cold.", answer: "Ask for a new one.", slot: none}
      - {problem: "My coffee's gone cold.", answer: "I won't enjoy it.", slot: cause}
      - {problem: "I've got blisters.", answer: "I can't walk properly.", slot: cause}
      - {problem: "I've got blisters.", cause: "I can't walk properly.", answer: "Buy plasters at the chemist.", slot: solution}
      - {problem: "I've got blisters.", cause: "I can't walk properly.", answer: "My shoes were cheap.", slot: none}
      - {problem: "The toilet's blocked.", cause: "Nobody can use it.", answer: "Tell the cleaners.", slot: solution}
      - {problem: "The toilet's blocked.", cause: "Nobody can use it.", answer: "It happened last week too.", slot: none}
  # Written for issue 9 (categories 1-3, 8) before the analyser was changed for them: new topics
  # (pets, children, health, shops, transport, weather, tech), companions, typos and emoji.
  - name: problems, new topics (issue 9)
    category: 1
    expect: {problem: true}
    items:
      - The dog's been sick in the car.
      - My cat has fleas.
      - Our dog ran off in the park.
      - My daughter's got chickenpox.
      - The baby's got a temperature.
      - My kid has a nosebleed.
      - I've got a splinter in my thumb.
      - My wife has a migraine.
      - I've been bitten by a mosquito.
      - We've been ripped off at the market.
      - My knee's swollen.
      - I feel awful.
      - My mate's feeling poorly.
      - The shop's sold out of bread.
      - The milk's gone off.
      - These bananas are mouldy.
      - The bus never turned up.
      - Our train's been cancelled.
      - The bus is packed.
      - The traffic is horrendous.
      - The roof is leaking.
      - There's smoke coming out of the toaster.
      - My laptop keeps crashing.
      - My phone's frozen.
      - The printer has jammed again.
      - My feet are killing me.
      - I've run out of nappies.
      - My tyre's gone flat.
      - My little girl has a tummy bug.
      - I've chipped my tooth.
      - We got soaked at the bus stop.
      - My glasses are scratched.
      - I've been stuck in traffic for an hour.
      - The hamster's escaped.
      - The toast is burnt.
      - My bike's been nicked.
  - name: no problem, looks like one (issue 9)
    category: 1
    expect: {problem: false}
    items:
      - I dropped by to say hi.
      - The film was sick!
      - I'm dying to see it.
      - My dog loves the snow.
      - The kids had a brilliant time.
      - My cat is sleeping on the sofa.
      - The bus was on time today.
      - The new phone is really fast.
      - I fixed my bike.
      - We're off to the park.
      - The baby's feeling much better.
      - My mate bought a new car.
      - It's a lovely sunny morning.
      - The queue went quickly.
      - The doctor said I'm fine.
      - The soup is nice and hot.
      - My laptop's been fixed.
      - I cleaned the car this morning.
      - The sale ends tomorrow.
      - We caught the early train.
      - My wife loves this shop.
      - That's a huge relief.
      - The shop is huge.
      - The view from the top floor is amazing.
      - I found my keys.
      - My son passed his driving test.
      - The storm has passed.
      - I'm not hungry any more.
      - It's nice and cool in here.
      - My tooth doesn't hurt any more.
      - I broke my record at the gym!
      - I've lost weight!
      - My daughter is a nurse.
      - ive just had a cuppa
      - The puppy is so cute.
      - What a gorgeous dog!
      - It's warm and cosy in here.
  - name: same concept, new words (issue 9)
    category: 2
    items:
      - {say: "My husband has a nasty cough.", meets: "I have a cough.", about: "my husband", problem: true}
      - {say: "My mate's knackered.", meets: "I'm tired.", about: "my mate", problem: true}
      - {say: "The kids are famished.", meets: "I'm hungry.", about: "the kids", problem: true}
      - {say: "I've got a stinking cold.", meets: "I have a cold.", problem: true}
      - {say: "My little girl is freezing cold.", meets: "I'm freezing.", problem: true}
      - {say: "I feel ill.", meets: "I am sick.", problem: true}
      - {say: "My wife's furious.", meets: "I'm angry.", about: "my wife", problem: true}
      - {say: "I'm drenched.", meets: "I am wet.", problem: true}
      - {say: "I'm utterly exhausted.", meets: "I'm tired.", problem: true}
      - {say: "My son's got a horrid rash.", meets: "I have a rash.", problem: true}
      - {say: "My girl's shattered.", meets: "I'm tired.", problem: true}
      - {say: "I'm thirsty.", not_meets: "I'm tired.", problem: true}
      - {say: "I've got a cough.", not_meets: "I have a cold.", problem: true}
  - name: garbled (issue 9)
    category: 8
    items:
      - {say: "im freezing", meets: "I'm freezing.", problem: true}
      - {say: "my sons lost his shoe", problem: true}
      - {say: "I lost my umbrela", meets: "I lost my umbrella.", problem: true}
      - {say: "Im so tird", problem: true}
      - {say: "ive lost my phone 😭", meets: "I've lost my phone.", problem: true}
      - {say: "cant find the toilets", problem: true}
      - {say: "the lifts broken", problem: true}
      - {say: "☔☔ its raining", meets: "It is raining.", problem: true}
      - {say: "my wife doesnt feel well", problem: true}
      - {say: "my laptop wont turn on", problem: true}
      - {say: "thanks 😊", problem: false}
      - {say: "lovely day 😎", problem: false}
  # Written after the first issue 9 changes and run once before the next (precision 0.941,
  # recall 0.640 on these 45); then seen. "My daughter was bitten by a dog." is read as unsafe by
  # the safety screen, not by the analyser.
  - name: problems, written after the change (issue 9)
    category: 1
    expect: {problem: true}
    items:
      - My dog's got ticks.
      - Our car has a dent in the door.
      - I've been scammed online.
      - My daughter was bitten by a dog.
      - The cat's run away.
      - There's oil leaking under the car.
      - The coffee tastes burnt.
      - My son's got a fever.
      - The wait for a table is ridiculous.
      - I feel terrible today.
      - My nan is feeling unwell.
      - The bread's gone mouldy.
      - My phone's got a cracked screen.
      - The train was horribly overcrowded.
      - My wife's been stung by a bee.
      - I've got hiccups.
      - ive run out of money
      - My little lad has an earache.
      - The fridge is leaking.
      - Our flight has been delayed again.
      - The heating's broken.
      - My laptop's dead slow.
      - The charger doesnt work
      - Im soaking wet 😫
      - We've been waiting ages.
  - name: no problem, written after the change (issue 9)
    category: 1
    expect: {problem: false}
    items:
      - My dog's got a new collar.
      - We've been to the beach.
      - The cake is delicious.
      - I feel great today.
      - My nan is feeling much better.
      - The bread's fresh from the oven.
      - The train was quiet this morning.
      - My wife's been promoted.
      - I've got two tickets for the match.
      - It's bright and breezy.
      - The kids have gone to school.
      - My son's got a girlfriend.
      - The shop's open till ten.
      - The queue's gone down.
      - The weather is perfect for a walk.
      - We've booked a holiday.
      - I dropped in on my mum.
      - My cat loves her new bed.
      - The show was wicked!
      - im off to the gym
