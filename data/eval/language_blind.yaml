# Blind language evaluation set (issue 9), written by a session that never saw the robot's code,
# run twice: on main before this set's round of work, and after it; never tuned on.
# Written without reading the robot's code, lexicons or other eval
# files (only the format comment of data/eval/language.yaml and the reader in bench_language.py).
# Utterances as mall visitors say them: British and American, typos, missing apostrophes,
# interjections, emoji, companions. Same item format as data/eval/language.yaml:
#   say: the utterance            problem: true/false (it states a problem of someone present)
#   meets: a phrase whose concept it must be     not_meets: a phrase it must not be
#   polarity: pos/neg             about: whom it is about, when not the speaker ("my wife")
# Slot tests (section `slots`) set up a learning dialogue and give one answer:
#   problem / cause: said first;  answer: the answer;  slot: cause, solution or none.
# Slot labels: `cause` = the consequence that makes it a problem ("I will get cold"), `solution` =
# what to do about it; an origin ("because the heating is off"), a refusal, a question or an
# unrelated remark is `none`. An answer of the other kind is labelled with the kind it is.
# `category` numbers are this set's own: 1 mishaps, 2 states, 3 lacks, 4 failures, 5 companions,
# 6 concept identity, 7 polarity and person, 8 word-spotter traps, 9 greetings / thanks / goodbyes,
# 10 questions, 11 small talk and solved problems, 12 slot tests.
sections:
  - name: blind mishaps
    category: 1
    expect: {problem: true}
    items:
      - Oh no, I've dropped my sandwich on the floor.
      - Ugh, I spilled my smoothie all down my jeans.
      - I think I left my purse in the changing rooms.
      - Ive lost my car keys
      - I just shut my finger in the door 😣
      - Somebody nicked my phone out of my bag.
      - I've gone and locked my keys in the car.
      - I fell down the escalator and banged my knee.
      - Bloody hell, I've missed the last bus home.
      - I dropped my glasses and the lens popped out.
      - I left my shopping bags on the train.
      - "Oops, I knocked a bottle of wine off the shelf and it smashed."
      - I scratched someone's car in the car park.
      - I got chewing gum stuck on my coat.
      - My heel just snapped off.
      - I've burnt my hand on the coffee cup.
      - I got a parking ticket.
      - I lost my ticket for the car park.
      - Oh god I think I've lost my passport
      - I slipped on a puddle near the entrance and hurt my wrist.
      - I accidentally threw away my receipt.
      - i dropped my earbud down the drain
  - name: blind states
    category: 2
    expect: {problem: true}
    items:
      - I'm absolutely starving.
      - Im so thirsty
      - It's baltic in here.
      - I'm boiling, it's way too hot in this shop.
      - I'm knackered.
      - I feel sick.
      - My head is pounding.
      - My back is killing me from all this walking.
      - I'm soaked through, it's chucking it down outside.
      - I'm lost, I have no idea where I am.
      - I'm really dizzy.
      - I'm bored out of my mind.
      - Ugh, I'm so stressed.
      - I'm desperate for the loo.
      - I've got blisters on both feet.
      - My eyes are streaming, I think it's hay fever.
      - I am so tired I could fall asleep standing up.
      - I'm running really late for my appointment.
      - It's too noisy in here, I can't think.
      - i feel really faint
      - I'm freezing my butt off 🥶
  - name: blind lacks
    category: 3
    expect: {problem: true}
    items:
      - I haven't got any cash on me.
      - I've got no signal in here.
      - There's no toilet roll in the ladies.
      - I've run out of battery.
      - We've run out of nappies.
      - I don't have a charger with me.
      - Theres nowhere to sit down
      - There aren't any trolleys left.
      - I've got no change for the parking meter.
      - I don't have a bag for all this stuff.
      - There are no parking spaces anywhere.
      - I forgot to bring my reading glasses so I can't read the menu.
      - We have nothing to eat for the kids.
      - I haven't got an umbrella and it's raining.
      - I've no idea how to get to the station.
  - name: blind failures
    category: 4
    expect: {problem: true}
    items:
      - The lift's broken again.
      - The elevator isnt working.
      - The escalator has stopped.
      - My card got declined.
      - The card machine won't take my card.
      - The wifi keeps dropping out.
      - My phone won't turn on.
      - The car won't start.
      - The ticket machine ate my ticket.
      - The toilets are out of order.
      - The hand dryer doesn't work.
      - My bus got cancelled.
      - The train is delayed by an hour.
      - "The self checkout keeps saying unexpected item in bagging area 🙄"
      - The cash machine is out of service.
      - My app won't load my tickets.
      - The barrier won't lift at the car park exit.
  - name: blind companions
    category: 5
    expect: {problem: true}
    items:
      - {say: My wife isn't feeling well., about: my wife}
      - {say: Our little one is exhausted., about: our little one}
      - {say: My mate's lost his wallet., about: my mate}
      - {say: "My son's got a nosebleed.", about: my son}
      - {say: My daughter is really hungry., about: my daughter}
      - {say: My husband has twisted his ankle., about: my husband}
      - {say: "Oh no, the baby's been sick everywhere.", about: the baby}
      - {say: My mum can't manage the stairs., about: my mum}
      - {say: My dog is too hot., about: my dog}
      - {say: My grandad needs the toilet urgently., about: my grandad}
      - {say: "The kids are bored stiff.", about: the kids}
      - {say: My friend cant find her car., about: my friend}
      - {say: "My boyfriend's phone died.", about: my boyfriend}
      - {say: Our toddler has wandered off., about: our toddler}
      - {say: "My little girl is scared of the lift 😢", about: my little girl}
      - {say: My nan is freezing., about: my nan}
  - name: blind concept identity
    category: 6
    expect: {problem: true}
    items:
      - {say: It's bitterly cold in here., meets: It is freezing., not_meets: I am hungry.}
      - {say: I'm frozen solid., meets: I am freezing., not_meets: The freezer is broken.}
      - {say: "I'm famished.", meets: I am hungry., not_meets: I am thirsty.}
      - {say: "I could eat a horse.", meets: I am hungry., not_meets: I am tired.}
      - {say: "I'm parched.", meets: I am thirsty., not_meets: I am hungry.}
      - {say: My head is killing me., meets: I have a headache., not_meets: My feet hurt.}
      - {say: My feet are killing me., meets: My feet hurt., not_meets: I have a headache.}
      - {say: "I'm shattered.", meets: I am tired., not_meets: I broke my glasses.}
      - {say: "I'm bored stiff.", meets: I am bored., not_meets: I am stiff from sitting.}
      - {say: "It's pouring down outside.", meets: It is raining., not_meets: I spilled my coffee.}
      - {say: "It's tipping it down.", meets: It is raining., not_meets: I dropped my ice cream.}
      - {say: I can't find my keys anywhere., meets: I lost my keys., not_meets: I lost my car.}
      - {say: "I've mislaid my car keys.", meets: I lost my keys., not_meets: I missed my bus.}
      - {say: My phone's dead., meets: My phone battery is flat., not_meets: I am dead tired.}
      - {say: "My mobile's out of juice.", meets: My phone battery is flat., not_meets: I am thirsty.}
      - {say: The lift is out of order., meets: The elevator is not working., not_meets: The toilets are out of order.}
      - {say: This queue is massive., meets: The line is very long., not_meets: I am lost.}
      - {say: "I've no idea where I parked.", meets: I forgot where I parked my car., not_meets: I got a parking ticket.}
      - {say: "It's way too loud in here.", meets: It is very noisy., not_meets: It is too hot.}
      - {say: "I'm roasting.", meets: I am too hot., not_meets: I am freezing.}
      - {say: "I'm dying for a wee.", meets: I need the toilet., not_meets: I am thirsty.}
      - {say: I spilt tea on my top., meets: I spilled my drink on my shirt., not_meets: I tore my shirt.}
      - {say: My wallet has been stolen., meets: Someone stole my wallet., not_meets: I forgot my wallet at home.}
      - {say: "Ive got a stinking cold", meets: I have a cold., not_meets: It is freezing.}
  - name: blind polarity and person
    category: 7
    expect: {problem: true}
    items:
      - {say: "I can't find the exit.", polarity: neg}
      - {say: "It isn't warm enough in here.", polarity: neg}
      - {say: "The lift doesn't work.", polarity: neg}
      - {say: "I'm not feeling great.", polarity: neg}
      - {say: My phone won't charge., polarity: neg}
      - {say: I lost my umbrella., polarity: pos}
      - {say: "I'm hungry.", polarity: pos}
      - {say: "It's raining.", polarity: pos}
      - {say: My son can't reach the sink in the toilets., polarity: neg, about: my son}
      - {say: "My partner doesn't have a coat.", polarity: neg, about: my partner}
      - {say: My sister is soaked., polarity: pos, about: my sister}
      - {say: "Our dog won't stop barking.", polarity: neg, about: our dog}
      - {say: My colleague hurt her hand., polarity: pos, about: my colleague}
      - {say: "My kids havent eaten since breakfast", polarity: neg, about: my kids}
  - name: blind word-spotter traps
    category: 8
    expect: {problem: false}
    items:
      - "I'm dying to see that new film."
      - This cake is wicked.
      - "No worries, I've found it."
      - The sale is crazy good.
      - "I've got loads of time."
      - These trainers are sick!
      - "That coffee was killer, honestly."
      - "I'm starving for a bargain today, haha."
      - "The new ride is insane 😂"
      - This place is the bomb.
      - "I could die happy after that burger."
      - I love the frozen yoghurt stall.
      - "That comedy show killed me, I was crying with laughter."
      - "I'm not cold at all, it's lovely in here."
      - "Nothing's wrong, just browsing."
      - "My phone's fully charged, thanks."
      - "I found my keys, they were in my pocket all along."
      - "The lift is working fine now."
      - "I'm freezing some leftovers for tomorrow, so I need freezer bags."
      - I'm here to buy a new umbrella for my holiday.
      - "The queue moved really quickly, which was nice."
      - "It's raining discounts in here today!"
      - We had a smashing time at the cinema.
      - "I'm mad about this shop."
      - "The kids are having the time of their lives."
      - "That was a wicked good pizza."
      - "The shoes are a steal at that price."
      - "Don't worry about me, I'm fine."
      - "I'm not lost, I'm just waiting for my husband."
      - "My wife loves this place."
  - name: blind greetings thanks goodbyes
    category: 9
    expect: {problem: false}
    items:
      - Hiya!
      - "Hello there, robot 👋"
      - Good morning.
      - "Hey, how's it going?"
      - Thanks a million.
      - Cheers mate.
      - "Thank you, that's really helpful."
      - Bye for now!
      - "See ya later"
      - "Right, I'm off. Take care."
      - "Ta, love."
  - name: blind questions
    category: 10
    expect: {problem: false}
    items:
      - What time does the mall close tonight?
      - Are you open on Sundays?
      - "When does the cinema open?"
      - Which floor is the food court on?
      - Do you know if Boots has a pharmacy?
      - "Is there a Starbucks in here?"
      - "What's your name?"
      - "Can you dance?"
      - How late is the supermarket open till?
  - name: blind small talk and solved problems
    category: 11
    expect: {problem: false}
    items:
      - "Lovely weather today, isn't it?"
      - "It's such a sunny day, perfect for shopping."
      - "What a beautiful morning ☀️"
      - "I'm just waiting for my friend, she'll be here in a minute."
      - "I was cold earlier but I'm warm now."
      - "We were lost but we've found the way."
      - "I had a headache this morning but it's gone."
      - "I'm having a great day."
      - "My daughter just got her exam results and she passed!"
      - "Just picking up a birthday present for my mum."
      - "The Christmas lights look amazing."
  - name: blind slot tests
    category: 12
    slots:
      # answers to "why is that a problem?" of the right kind (a consequence)
      - {problem: "It's freezing in here.", answer: "I'll catch a cold.", slot: cause}
      - {problem: "I've lost my car keys.", answer: "cant get home", slot: cause}
      - {problem: "My phone is dead.", answer: "I won't be able to call a taxi.", slot: cause}
      - {problem: "I'm starving.", answer: "Well I'll get really grumpy, won't I", slot: cause}
      - {problem: "The lift is broken.", answer: "I can't get the pushchair upstairs.", slot: cause}
      - {problem: "It's chucking it down outside.", answer: "soaked", slot: cause}
      - {problem: "The queue is massive.", answer: "I'll miss my train.", slot: cause}
      - {problem: "My son is bored.", answer: "He'll start playing up.", slot: cause}
      # origin instead of consequence: why it happens, not why it is bad. Written as `slot: none`
      # (the format then had no origin slot); relabelled `origin` when the robot learned to keep
      # origins as a relation of their own (a cause stored as a consequence is still wrong).
      - {problem: "It's freezing in here.", answer: "Because the heating is off.", slot: origin}
      - {problem: "The queue is massive.", answer: "They've only got one till open.", slot: origin}
      - {problem: "I'm soaked.", answer: "Because it's raining.", slot: origin}
      - {problem: "My phone is dead.", answer: "I forgot to charge it last night.", slot: origin}
      # a solution given where a cause was asked for: it is a solution, not a cause
      - {problem: "It's freezing in here.", answer: "Just put a jumper on.", slot: solution}
      - {problem: "I'm thirsty.", answer: "I should get some water.", slot: solution}
      # answers to "how can it be solved?" of the right kind
      - {problem: "It's freezing in here.", cause: "I'll catch a cold.", answer: "By putting a jumper on.", slot: solution}
      - {problem: "I've lost my car keys.", cause: "I can't get home.", answer: "ask at lost property", slot: solution}
      - {problem: "My phone is dead.", cause: "I can't call a taxi.", answer: "Charge it at the charging point by the lifts.", slot: solution}
      - {problem: "I'm starving.", cause: "I'll get grumpy.", answer: "Grab a bite at the food court.", slot: solution}
      - {problem: "The queue is massive.", cause: "I'll miss my train.", answer: "Use the self checkout instead.", slot: solution}
      - {problem: "It's pouring down.", cause: "I'll get soaked.", answer: "umbrella", slot: solution}
      - {problem: "My feet hurt.", cause: "I can't walk any more.", answer: "You could sit on one of the benches.", slot: solution}
      # a consequence given where a solution was asked for: not a solution (the cause is already known)
      - {problem: "It's freezing in here.", cause: "I'll catch a cold.", answer: "I'll get ill.", slot: none}
      # unrelated remarks, refusals and questions: nothing to store
      - {problem: "It's freezing in here.", answer: "What time does the shop shut?", slot: none}
      - {problem: "I'm starving.", answer: "I don't know.", slot: none}
      - {problem: "I'm starving.", cause: "I'll get grumpy.", answer: "Haha no idea mate.", slot: none}
      - {problem: "The lift is broken.", cause: "I can't get upstairs.", answer: "Nice shoes in that window.", slot: none}
      - {problem: "My phone is dead.", cause: "I can't call a taxi.", answer: "Whatever.", slot: none}
      - {problem: "The queue is massive.", answer: "Never mind, forget it.", slot: none}
