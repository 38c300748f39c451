# The language evaluation set: utterances as people say them, labelled by hand.
# bench/bench_language.py reads it and prints problem-detection precision and recall,
# concept-match accuracy, polarity and person accuracy, the false-suggestion rate and the
# wrong-slot rate. Written as people talk (British and American, typos, companions), not from
# the lexicons. Each section gives defaults for its items; an item is a string or a mapping:
#   say: the utterance            problem: true/false (it states a problem of someone present)
#   meets: a phrase whose concept it must be     not_meets: a phrase it must not be
#   polarity: pos/neg             about: whom it is about, when not the speaker ("my wife")
# Slot tests (section `slots`) set up a learning dialogue and give one answer:
#   problem / cause: said first;  answer: the answer;  slot: cause (a consequence: what the
#   problem leads to), origin (where it came from), solution or none.
sections:
  - name: mishaps
    category: 1
    expect: {problem: true}
    items:
      - I dropped my ice cream.
      - I forgot my wallet.
      - Oh no, I've lost my keys.
      - Oops, I spilled my coffee.
      - I spilt tea all over my trousers.
      - I broke my glasses.
      - I just missed my bus.
      - We missed the last train.
      - I locked myself out of the car.
      - I tripped on the stairs.
      - My son fell off the slide.
      - I cut my finger on the packaging.
      - I burnt my tongue on the soup.
      - Someone stole my bike.
      - My bag was stolen.
      - I forgot my umbrella at home.
      - I lost my phone somewhere in the mall.
      - I dropped my phone and the screen cracked.
      - Damn, I forgot my shopping list.
      - Whoops, I knocked over the display.
      - I twisted my ankle.
      - I've misplaced my glasses.
      - My daughter lost her teddy.
      - I slipped on the wet floor.
      - I've torn my jacket.
      - I scratched my car in the car park.
      - I forgot my PIN.
      - Uh oh, I spilled juice on the floor.
      - I bumped my head on the shelf.
      - I've ruined my new shoes in the puddles.
      - I lost my little boy for a moment.
      - I dropped my keys down the drain.
      - I forgot to buy milk.
      - I lost my ticket for the car park.
      - My husband forgot his medication.
      - I've lost my purse.
      - i lost my wallet
      - I droped my ice cream
      - Oh dear, I broke a glass.
      - My kid dropped his juice.
  - name: wrong states
    category: 1
    expect: {problem: true}
    items:
      - The lift is out of order.
      - The escalator is broken.
      - My phone is dead.
      - My phone battery is flat.
      - The toilets are closed.
      - The train is late.
      - My flight is delayed.
      - The car park is full.
      - The cash machine is out of service.
      - I'm out of cash.
      - We've run out of nappies.
      - There's no toilet paper.
      - I have no money left.
      - My car won't start.
      - The door is stuck.
      - The card machine is down.
      - The shop I wanted is closed.
      - My shoes are soaked through.
      - My shoelace is broken.
      - The bus was cancelled.
      - The floor is sticky.
      - My tyre is flat.
      - The lights are out in the toilets.
      - My ticket is missing.
      - The vending machine is jammed.
      - My bag is torn.
      - The table is dirty.
      - The baby's nappy is dirty.
      - The coffee machine is out of order.
      - My card has been declined.
  - name: states and feelings
    category: 1
    expect: {problem: true}
    items:
      - I'm freezing.
      - It's bitterly cold today.
      - I'm starving.
      - I'm so thirsty.
      - I'm knackered.
      - I feel sick.
      - I've got a headache.
      - I have a nasty cough.
      - My feet are killing me.
      - My back hurts.
      - My knee aches.
      - I'm soaked.
      - I'm drenched.
      - It's pouring down.
      - It's chucking it down outside.
      - I'm bored out of my mind.
      - I'm lonely.
      - I feel dizzy.
      - I'm really stressed.
      - I'm sweating buckets.
      - It's boiling in here.
      - I'm exhausted.
      - I'm shattered.
      - I'm so tired.
      - I'm worn out.
      - I'm peckish.
      - I'm famished.
      - My throat is sore.
      - I'm chilly.
      - I feel cold.
      - It's so noisy here.
      - The music is too loud.
      - I'm lost.
      - We're lost.
      - I'm scared of the escalator.
      - My hands are frozen.
      - Brr, it's icy out there.
      - I'm freezng.
      - im so hungry
      - I'm soooo tired 😩
  - name: inability and refusal
    category: 1
    expect: {problem: true, polarity: neg}
    items:
      - I can't find the car park.
      - We can't find the car park.
      - My kid won't stop screaming.
      - I cant find my car.
      - I can't sleep.
      - I don't have an umbrella.
      - I can't reach the top shelf.
      - I can't hear anything in here.
      - The baby won't stop crying.
      - My phone won't charge.
      - I can't afford a taxi.
      - I won't make it to the station in time.
      - I won't catch my flight.
      - I can't remember where I parked.
      - I cant see a thing.
      - I can't open this door.
      - I can't get my card out of the machine.
      - I don't know where the toilets are.
      - My son can't find his shoe.
      - I can't walk any further.
  - name: openers
    category: 1
    expect: {problem: true}
    items:
      - Oh no, it's raining.
      - Oops, I dropped my sandwich.
      - Excuse me, the lift is broken.
      - Excuse me, I can't find the exit.
      - Oh no, my phone is dead.
      - Sorry to bother you, I've lost my son.
      - Excuse me, I'm so thirsty.
      - Ugh, it's freezing.
      - Oh dear, I've forgotten my wallet.
      - Blimey, it's hot in here.
  - name: unrelated
    category: 1
    expect: {problem: false}
    items:
      - What a lovely day.
      - My coat is new.
      - I like this mall.
      - The shops are open until nine.
      - I'm meeting my sister for lunch.
      - I bought a new scarf.
      - The weather is nice today.
      - It's sunny outside.
      - My wife loves this café.
      - We're just browsing.
      - I'm looking for a present for my dad.
      - This place is huge.
      - Nice to meet you.
      - I'm from Leeds.
      - My name is Tom.
      - I work in the bookshop.
      - My son is five.
      - The ice cream here is great.
      - I had a great time.
      - I found my keys.
      - My phone is charged.
      - The lift is working again.
      - I'm warm enough, thanks.
      - I'm not cold.
      - I'm not hungry at all.
      - It isn't raining any more.
      - The train is on time.
      - We caught our flight.
      - My car started fine.
      - I love the rain.
      - I'm going to the cinema later.
      - I like your voice.
      - That's a nice umbrella.
      - I'll catch my flight.
      - My husband is happy.
      - The kids are having fun.
      - I've got a new phone.
      - I had lunch at the food court.
      - We are waiting for my mum.
      - The music is nice.
      - I'm fine.
      - Everything is fine.
      - I'm good, thanks.
      - Right, I'm off now, see you.
      - Cheers!
      - Brilliant, ta.
      - Tell me everything you know.
      - How do you know that?
      - What time is it?
      - Where is the bookshop?
      - My coat is blue.
      - I bought my ticket online.
      - I washed my car yesterday.
      - It's a lovely mall.
      - The new shop looks nice.
      - I'm on my lunch break.
      - I'm just having a coffee.
      - I love shopping here.
      - My daughter is at school.
      - The fountain is pretty.
  - name: advice and means
    category: 5
    expect: {problem: false}
    items:
      - Wear a coat.
      - By wearing a coat.
      - You should take an umbrella.
      - Drink some water.
      - Take the lift at the end of the hall.
      - Try the café on the first floor.
      - Ask at the information desk.
      - Sit down on a bench for a bit.
      - By taking the stairs.
      - With an umbrella.
      - Just wear gloves.
      - You could buy a hot chocolate.
      - Eating something helps.
      - A warm drink would help.
      - Maybe take a taxi.
  - name: same concept, other words
    category: 2
    items:
      - {say: "My wife is freezing.", meets: "I am freezing.", about: "my wife", problem: true}
      - {say: "My husband is hungry.", meets: "I'm hungry.", about: "my husband", problem: true}
      - {say: "We can't find the car park.", meets: "I can't find the car park.", problem: true, polarity: neg}
      - {say: "My kids are starving.", meets: "I'm hungry.", about: "my kids", problem: true}
      - {say: "He is freezing.", meets: "It is freezing.", about: "he", problem: true}
      - {say: "She's exhausted.", meets: "I'm tired.", about: "she", problem: true}
      - {say: "My mum is cold.", meets: "I feel cold.", about: "my mum", problem: true}
      - {say: "I feel cold.", meets: "I am cold.", problem: true}
      - {say: "I'm feeling cold.", meets: "I am cold.", problem: true}
      - {say: "I'm getting cold.", meets: "I will get cold.", problem: true}
      - {say: "I'm becoming tired.", meets: "I'm getting tired.", problem: true}
      - {say: "I have a nasty cough.", meets: "I have a cough.", problem: true}
      - {say: "I've got a cough.", meets: "I have a cough.", problem: true}
      - {say: "I've got a terrible headache.", meets: "I have a headache.", problem: true}
      - {say: "I am chilly.", meets: "I am cold.", problem: true}
      - {say: "It's icy.", meets: "It is cold.", problem: true}
      - {say: "I'm famished.", meets: "I'm hungry.", problem: true}
      - {say: "I'm ravenous.", meets: "I'm hungry.", problem: true}
      - {say: "I'm starving.", meets: "I'm hungry.", problem: true}
      - {say: "I'm parched.", meets: "I'm thirsty.", problem: true}
      - {say: "I'm drenched.", meets: "I'm wet.", problem: true}
      - {say: "I'm soaked.", meets: "I'm wet.", problem: true}
      - {say: "I'm weary.", meets: "I'm tired.", problem: true}
      - {say: "I'm fatigued.", meets: "I am tired.", problem: true}
      - {say: "I'm furious.", meets: "I'm angry.", problem: true}
      - {say: "I'm cross.", meets: "I'm angry.", problem: true}
      - {say: "I'm frightened.", meets: "I'm scared.", problem: true}
      - {say: "I feel ill.", meets: "I feel sick.", problem: true}
      - {say: "I've misplaced my keys.", meets: "I lost my keys.", problem: true}
      - {say: "I've mislaid my keys.", meets: "I lost my keys.", problem: true}
      - {say: "It's pouring.", meets: "It is raining.", problem: true}
      - {say: "It's drizzling.", meets: "It's raining.", problem: true}
      - {say: "My feet hurt.", meets: "My feet will hurt.", problem: true}
      - {say: "My wife can't find the exit.", meets: "I can't find the exit.", about: "my wife", problem: true, polarity: neg}
      - {say: "My son is bored.", meets: "I'm bored.", about: "my son", problem: true}
      - {say: "My friend is lost.", meets: "I am lost.", about: "my friend", problem: true}
      - {say: "Our baby is tired.", meets: "I'm tired.", about: "our baby", problem: true}
      - {say: "My phone is dead.", not_meets: "I am dead tired.", problem: true}
      - {say: "My phone is dead.", not_meets: "My phone is charged.", problem: true}
      - {say: "My feet will hurt.", not_meets: "I will hurt.", problem: true}
      - {say: "I'm freezing.", not_meets: "I'm hot.", problem: true}
      - {say: "My coat is new.", not_meets: "I need a coat.", problem: false}
      - {say: "I dropped my ice cream.", meets: "I dropped my ice cream!", problem: true}
      - {say: "I'm soooo hungry!!", meets: "I am hungry.", problem: true}
      - {say: "The lift is out of order.", meets: "The lift is out of order!", problem: true}
  - name: negation
    category: 4
    items:
      - {say: "I won't catch my flight.", polarity: neg, problem: true, not_meets: "I'll catch my flight."}
      - {say: "I'll catch my flight.", polarity: pos, problem: false, not_meets: "I won't catch my flight."}
      - {say: "I'm not freezing.", polarity: neg, problem: false, not_meets: "I'm freezing."}
      - {say: "It isn't raining.", polarity: neg, problem: false, not_meets: "It is raining."}
      - {say: "I don't feel tired.", polarity: neg, problem: false, not_meets: "I feel tired."}
      - {say: "I can't find my keys.", polarity: neg, problem: true, not_meets: "I find my keys."}
      - {say: "I cant find my keys", polarity: neg, problem: true, meets: "I can't find my keys."}
      - {say: "I dont have a coat", polarity: neg, problem: true, meets: "I don't have a coat."}
      - {say: "I won't be able to get home.", polarity: neg, problem: true, meets: "I can't get home."}
      - {say: "I'm never hungry in the morning.", polarity: neg, problem: false}
      - {say: "My phone won't charge.", polarity: neg, problem: true, not_meets: "My phone charges."}
      - {say: "We won't make it in time.", polarity: neg, problem: true}
      - {say: "I'm not going to make my train.", polarity: neg, problem: true}
      - {say: "I'm not cold at all, actually.", polarity: neg, problem: false}
      - {say: "It's not too bad.", polarity: neg, problem: false}
  - name: robustness
    category: 8
    items:
      - {say: "ive lost my keys", meets: "I've lost my keys.", problem: true}
      - {say: "i dont have an umbrella", meets: "I don't have an umbrella.", problem: true, polarity: neg}
      - {say: "i cant find the exit", meets: "I can't find the exit.", problem: true, polarity: neg}
      - {say: "im freezing", meets: "I'm freezing.", problem: true}
      - {say: "I'm freezing 🥶", meets: "I'm freezing.", problem: true}
      - {say: "I'm so cold ❄️❄️", meets: "I am cold.", problem: true}
      - {say: "Its raining 🌧", meets: "It is raining.", problem: true}
      - {say: "IM SO HUNGRY", meets: "I am hungry.", problem: true}
      - {say: "i'm starvin", problem: true}
      - {say: "I'm exausted", meets: "I'm exhausted.", problem: true}
      - {say: "I'm freezng", meets: "I'm freezing.", problem: true}
      - {say: "i forgot my umbrela", meets: "I forgot my umbrella.", problem: true}
      - {say: "My feet are sore 😣", problem: true}
      - {say: "wont stop raining", problem: true, polarity: neg}
      - {say: "I lost my keys!!!", meets: "I lost my keys.", problem: true}
  - name: origins and consequences
    category: 9
    # Asked why a problem is a problem, people say where it came from (slot: origin) or what
    # it leads to (slot: cause, a consequence). A cause stored with the other relation is a
    # wrong slot; a problem of its own with its own origin is neither (slot: none).
    slots:
      - {problem: "My back hurts.", answer: "I carried heavy bags.", slot: origin}
      - {problem: "My back hurts.", answer: "From carrying all the shopping.", slot: origin}
      - {problem: "My back hurts.", answer: "Because I lifted a heavy box.", slot: origin}
      - {problem: "My feet hurt.", answer: "I've been walking all day.", slot: origin}
      - {problem: "My feet hurt.", answer: "After all this walking.", slot: origin}
      - {problem: "I'm so tired.", answer: "Because I slept badly.", slot: origin}
      - {problem: "I'm tired.", answer: "I didn't sleep last night.", slot: origin}
      - {problem: "I have a headache.", answer: "I stared at my screen all morning.", slot: origin}
      - {problem: "My stomach hurts.", answer: "I ate too much cake.", slot: origin}
      - {problem: "I'm exhausted.", answer: "I've been standing since six.", slot: origin}
      - {problem: "My legs are sore.", answer: "I ran a marathon yesterday.", slot: origin}
      - {problem: "I'm sunburnt.", answer: "I sat in the sun for hours.", slot: origin}
      - {problem: "My hands are freezing.", answer: "I forgot my gloves at home.", slot: origin}
      - {problem: "I'm soaked.", answer: "I got caught in the rain.", slot: origin}
      - {problem: "I'm late.", answer: "I got stuck in traffic.", slot: origin}
      - {problem: "I feel sick.", answer: "I ate something bad at lunch.", slot: origin}
      - {problem: "My eyes hurt.", answer: "From reading in the dark.", slot: origin}
      - {problem: "I'm starving.", answer: "I skipped breakfast.", slot: origin}
      - {problem: "My knee hurts.", answer: "I fell off my bike last week.", slot: origin}
      - {problem: "My throat is sore.", answer: "Because of all the shouting at the match.", slot: origin}
      - {problem: "My back hurts.", answer: "I can't carry my shopping.", slot: cause}
      - {problem: "My back hurts.", answer: "I won't be able to work.", slot: cause}
      - {problem: "My feet hurt.", answer: "I can't walk home.", slot: cause}
      - {problem: "I'm so tired.", answer: "I might fall asleep on the bus.", slot: cause}
      - {problem: "I'm late.", answer: "I'll miss my train.", slot: cause}
      - {problem: "I have a headache.", answer: "I won't be able to concentrate.", slot: cause}
      - {problem: "It is freezing.", answer: "I got cold.", slot: cause}
      - {problem: "It is freezing.", answer: "My feet hurt after all this walking.", slot: none}
      - {problem: "I'm tired.", answer: "My head hurts after the loud music.", slot: none}
  - name: idioms
    category: 2
    items:
      - {say: "I can't bear this noise.", meets: "The noise is annoying.", problem: true}
      - {say: "I can't stand the cold.", meets: "I hate the cold.", problem: true}
      - {say: "My wife can't stand the queues.", meets: "I hate the queues.", problem: true}
      - {say: "I'm fed up with the queue.", meets: "The queue is annoying.", problem: true}
      - {say: "I'm sick and tired of waiting.", meets: "I hate waiting.", problem: true}
      - {say: "I've had enough of this music.", meets: "The music is annoying.", problem: true}
      - {say: "This beeping is driving me mad.", meets: "The beeping is annoying.", problem: true}
      - {say: "The noise is driving me up the wall.", meets: "The noise is annoying.", problem: true}
      - {say: "The kids are doing my head in.", meets: "The kids are annoying.", problem: true}
      - {say: "It's raining cats and dogs.", meets: "It's raining.", problem: true}
      - {say: "It's bucketing down out there.", meets: "It is raining.", problem: true}
      - {say: "It's chucking it down.", meets: "It's raining.", problem: true}
      - {say: "It's brass monkeys today.", meets: "It is freezing.", problem: true}
      - {say: "I'm freezing my toes off.", meets: "I am freezing.", problem: true}
      - {say: "I'm a bit under the weather.", meets: "I feel ill.", problem: true}
      - {say: "My husband is under the weather.", meets: "I'm ill.", about: "my husband", problem: true}
      - {say: "I'm dead on my feet.", meets: "I'm tired.", problem: true}
      - {say: "I'm on my last legs.", meets: "I'm tired.", problem: true}
      - {say: "I could eat a horse.", meets: "I am hungry.", problem: true}
      - {say: "I've got a frog in my throat.", meets: "I've got a sore throat.", problem: true}
      - {say: "My back is killing me.", meets: "My back hurts.", problem: true}
      - {say: "I'm sweating buckets.", meets: "I'm hot.", problem: true}
      - {say: "I'm bored stiff.", meets: "I'm bored.", problem: true}
      - {say: "I'm running late.", meets: "I'm late.", problem: true}
      - {say: "The card machine has given up the ghost.", meets: "The card machine is broken.", problem: true}
      - {say: "I can't stand up.", not_meets: "I hate up.", problem: true, polarity: neg}
      - {say: "I'm over the moon.", problem: false}
      - {say: "We're on cloud nine today.", problem: false}
      - {say: "I'm right as rain now.", problem: false, not_meets: "It's raining."}
      - {say: "That was a piece of cake.", problem: false}
      - {say: "I'm tickled pink with my new coat.", problem: false}
  - name: conditionals that teach nothing
    category: 7
    expect: {problem: false}
    items:
      - If you see my wife, tell her I'm here.
      - If only it were Friday.
      - When I'm happy, I sing.
      - If you're hungry, the food court is upstairs.
      - Call me when you're ready.
      - If you want, I can help.
      - If I had known, I would have come earlier.
      - When you get to the top, turn left.
      - If you like shoes, the sale is on.
      - When my daughter visits, we go to the cinema.
  - name: one-sentence teaching
    category: 7
    # Lesson tests: `say` in one sentence (then `then`, the answer to a why, if given) on an
    # empty knowledge base; the triple that must be learned (phrases, compared as concepts),
    # or `learns: none`.
    lessons:
      - {say: "When it snows, the pavement gets slippery, so wear boots with a good grip.", problem: "It's snowing.", cause: "The pavement will get slippery.", solution: "Wear boots with a good grip."}
      - {say: "If it rains you'll get wet, so take an umbrella.", problem: "It is raining.", cause: "I will get wet.", solution: "Take an umbrella."}
      - {say: "If you're tired, you can sit on a bench.", then: "I might fall asleep.", problem: "I'm tired.", cause: "I will fall asleep.", solution: "Sit on a bench."}
      - {say: "Whenever I'm cold I drink a hot tea.", then: "I might get ill.", problem: "I am cold.", cause: "I will get ill.", solution: "Drink a hot tea."}
      - {say: "You should wear a coat when it's freezing, because you'll get cold.", problem: "It is freezing.", cause: "I will get cold.", solution: "Wear a coat."}
      - {say: "If the train is late, you'll miss your flight, so take a taxi.", problem: "The train is late.", cause: "I will miss my flight.", solution: "Take a taxi."}
      - {say: "Once you're hungry you get grumpy, so eat a snack.", problem: "I'm hungry.", cause: "I get grumpy.", solution: "Eat a snack."}
      - {say: "When it's hot, drink plenty of water, and stay in the shade.", then: "You can get dehydrated.", problem: "It's hot.", cause: "I will get dehydrated.", solution: "Drink plenty of water."}
      - {say: "If your feet hurt, take the lift at the end of the hall.", then: "I can't walk.", problem: "My feet hurt.", cause: "I can't walk.", solution: "Take the lift at the end of the hall."}
      - {say: "When I'm tired I get grumpy.", problem: "I'm tired.", cause: "I get grumpy."}
      - {say: "I get wet when it rains.", problem: "It's raining.", cause: "I will get wet."}
      - {say: "When you can't find your keys, ask at the information desk.", then: "I can't get home.", problem: "I can't find my keys.", cause: "I can't get home.", solution: "Ask at the information desk."}
      - {say: "If it's bucketing down, you'll get soaked, so take an umbrella.", problem: "It's raining.", cause: "I'll get soaked.", solution: "Take an umbrella."}
      - {say: "If you see my wife, tell her I'm here.", learns: none}
      - {say: "If only it were Friday.", learns: none}
      - {say: "When I'm happy, I sing.", learns: none}
      - {say: "If you're hungry, the food court is upstairs.", learns: none}
      - {say: "It was raining when I arrived.", learns: none}
      - {say: "If I had an umbrella, I wouldn't get wet.", learns: none}
      - {say: "When is the shop open?", learns: none}
      - {say: "If you're hungry, you'll love the food court.", learns: none}
  - name: slots
    category: 5
    slots:
      - {problem: "It is freezing.", answer: "By wearing a coat.", slot: none}
      - {problem: "It is freezing.", answer: "I will get cold.", slot: cause}
      - {problem: "It is freezing.", answer: "Wear a coat.", slot: none}
      - {problem: "It is freezing.", answer: "You should wear a coat.", slot: none}
      - {problem: "It is freezing.", answer: "Wearing a coat helps.", slot: none}
      - {problem: "It is freezing.", answer: "A coat would help.", slot: none}
      - {problem: "It is freezing.", answer: "With a warm coat.", slot: none}
      - {problem: "It is freezing.", answer: "By drinking something hot.", slot: none}
      - {problem: "It is freezing.", answer: "Because I'll catch a cold.", slot: cause}
      - {problem: "It is freezing.", answer: "I might get ill.", slot: cause}
      - {problem: "It is freezing.", answer: "What do you mean?", slot: none}
      - {problem: "The train is late.", answer: "I won't catch my flight.", slot: cause}
      - {problem: "The train is late.", answer: "Take a taxi.", slot: none}
      - {problem: "I'm hungry.", answer: "I will faint.", slot: cause}
      - {problem: "I'm hungry.", answer: "Eat a sandwich.", slot: none}
      - {problem: "I'm hungry.", answer: "By eating something.", slot: none}
      - {problem: "It's raining.", answer: "I'll get soaked.", slot: cause}
      - {problem: "It's raining.", answer: "Take an umbrella.", slot: none}
      - {problem: "It's raining.", answer: "Just use an umbrella.", slot: none}
      - {problem: "My phone is dead.", answer: "I can't call my wife.", slot: cause}
      - {problem: "My phone is dead.", answer: "Charge it at the kiosk.", slot: none}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "By wearing a coat.", slot: solution}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "My sister always knew what to do.", slot: none}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "I will get cold.", slot: none}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "Wear a coat.", slot: solution}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "A warm coat.", slot: solution}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "I would wear a coat.", slot: solution}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "Wearing a scarf helps.", slot: solution}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "My mum used to knit.", slot: none}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "I know what to do.", slot: none}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "It is very cold outside.", slot: none}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "What a lovely day.", slot: none}
      - {problem: "It is freezing.", cause: "I will get cold.", answer: "My coat is new.", slot: none}
      - {problem: "The train is late.", cause: "I won't catch my flight.", answer: "Take a taxi.", slot: solution}
      - {problem: "The train is late.", cause: "I won't catch my flight.", answer: "The taxis are always busy.", slot: none}
      - {problem: "The train is late.", cause: "I won't catch my flight.", answer: "You could take a taxi.", slot: solution}
      - {problem: "I'm hungry.", cause: "I will faint.", answer: "Eat a sandwich.", slot: solution}
      - {problem: "I'm hungry.", cause: "I will faint.", answer: "My husband is a chef.", slot: none}
      - {problem: "I'm hungry.", cause: "I will faint.", answer: "By eating something.", slot: solution}
      - {problem: "I'm hungry.", cause: "I will faint.", answer: "I'm starving.", slot: none}
      - {problem: "It's raining.", cause: "I'll get wet.", answer: "Take an umbrella.", slot: solution}
      - {problem: "It's raining.", cause: "I'll get wet.", answer: "The weather was nice yesterday.", slot: none}
      - {problem: "It's raining.", cause: "I'll get wet.", answer: "Take the lift at the end of the hall.", slot: solution}
      - {problem: "My phone is dead.", cause: "I can't call my wife.", answer: "Charge it at the kiosk.", slot: solution}
      - {problem: "My phone is dead.", cause: "I can't call my wife.", answer: "My wife never answers anyway.", slot: none}
