# Blind language evaluation set (blind4), written without reading the robot's code, lexicons or
# other eval files: only the product background, the suite format and the item format.
# Utterances as mall visitors say them: British and American, young and old, terse and chatty,
# typos, missing apostrophes, interjections and emoji. Same item format as language.yaml:
#   say, problem (true/false), meets, not_meets, polarity (pos/neg), about; section `slots` holds
#   slot tests {problem, cause?, answer, slot: cause|origin|solution|none}.
sections:
  - name: blind4 mishaps
    expect: {problem: true}
    items:
      - "Oh no, I've dropped my ice lolly on the floor."
      - "Ugh, I've spilt my smoothie all down my top."
      - "i spilled my latte all over my laptop bag"
      - "Argh, I've just snapped my shoelace."
      - "Ive lost my car keys somewhere in here"
      - "My phone just died 😩"
      - "I dropped my sunglasses down the side of the escalator."
      - "I left my shopping bags in the cinema and now they've gone."
      - "I've locked my keys in the boot, what an idiot."
      - "I can't remember where I parked the car."
      - "I've gone and lost my parking ticket."
      - "Ow! I've just been stung by a wasp!"
      - "I've got a massive blister on my heel from these new shoes."
      - "I've got the hiccups and they won't stop."
      - "I'm sunburnt to a crisp, I look like a lobster."
      - "Got a paper cut opening this box, ouch."
      - "I banged my head on that shelf."
      - "The heel's come off my shoe."
      - "The zip on my coat has bust."
      - "My contact lens just fell out."
      - "Eww, I've trodden in chewing gum."
      - "Someone's nicked my purse!"
      - "my wallet got stolen on the bus on the way here"
      - "I've ripped my jeans on that bench."
      - "The vending machine took my money and didn't give me anything."
      - "I put the wrong PIN in three times and now my card's blocked."
      - "I've missed the start of my film, it started twenty minutes ago."
      - "Can't find my cinema ticket anywhere."
      - "Our car won't start."
      - "Whoops, knocked a whole bottle of water over my jacket."
      - "Oh for god's sake, I left my purse at home."
      - "I've spilled coke all over the seat in the food court."
  - name: blind4 states and feelings
    expect: {problem: true}
    items:
      - "I'm absolutely starving."
      - "I'm gasping for a drink."
      - "So parched right now"
      - "I'm knackered."
      - "I'm so tired I could drop."
      - "I feel a bit sick to be honest."
      - "I think I'm going to faint."
      - "I've got a splitting headache."
      - "My back is killing me."
      - "My feet are killing me."
      - "I'm boiling in here."
      - "It's baking hot in this shop."
      - "It's freezing in the cinema, they've got the air con on full."
      - "I'm bursting for the loo."
      - "I really really need a wee"
      - "My hay fever is driving me mad today."
      - "I've come out in a rash all over my arms."
      - "My eyes are itching like crazy."
      - "I'm soaked through, it's chucking it down outside."
      - "I'm bored out of my mind."
      - "Im lost, I cant find the way out"
      - "I'm so stressed out, everything's going wrong today."
      - "I'm allergic to nuts and I don't know what's in this cake."
      - "I've got terrible toothache."
      - "I feel really dizzy."
      - "Gosh, I've got awful cramp in my leg."
  - name: blind4 lacks
    expect: {problem: true}
    items:
      - {say: "I haven't got a pound coin for the trolley.", polarity: neg}
      - {say: "I've got no signal in here at all.", polarity: neg}
      - {say: "There's no wifi in this place?!", polarity: neg}
      - {say: "I don't have any cash and they only take cash.", polarity: neg}
      - "We've run out of nappies."
      - {say: "I haven't brought my charger.", polarity: neg}
      - {say: "I haven't got my reading glasses with me.", polarity: neg}
      - {say: "There are no seats anywhere in the food court.", polarity: neg}
      - {say: "There's no loo roll in the ladies.", polarity: neg}
      - {say: "There's no soap in the gents.", polarity: neg}
      - {say: "I don't have enough money for the bus home.", polarity: neg}
      - "Nowhere to sit and my legs are going."
  - name: blind4 failures
    expect: {problem: true}
    items:
      - {say: "The lift isn't working.", polarity: neg}
      - "The escalator's broken again."
      - "The card machine keeps declining my card."
      - "The self checkout keeps saying unexpected item in the bagging area."
      - {say: "My phone won't turn on.", polarity: neg}
      - "The wifi keeps dropping out."
      - {say: "The hand dryer doesn't work.", polarity: neg}
      - {say: "The charging point for my car isn't working.", polarity: neg}
      - {say: "the ticket machine wont take my card", polarity: neg}
      - {say: "The car park barrier won't go up.", polarity: neg}
      - {say: "The app won't load my tickets.", polarity: neg}
      - "The baby change room is locked."
      - {say: "My car won't start, the battery's dead.", polarity: neg}
      - "The cash machine's swallowed my card."
  - name: blind4 queues noise crowds
    expect: {problem: true}
    items:
      - "The queue for the tills is massive."
      - "We've been waiting ages for a table."
      - "It's so noisy in here I can't hear myself think."
      - "The music in that shop is way too loud."
      - "It's absolutely rammed in here, I can't move."
      - "This line is taking forever, I'm gonna be late."
  - name: blind4 companions
    expect: {problem: true}
    items:
      - {say: "My wife's got a migraine.", about: my wife}
      - {say: "Our little one needs changing.", about: our little one}
      - {say: "My mate's locked himself out of his car.", about: my mate}
      - {say: "My husband is feeling faint.", about: my husband}
      - {say: "My daughter's been stung by a wasp.", about: my daughter}
      - {say: "My gran can't manage the stairs.", about: my gran}
      - {say: "My boyfriend's lost his wallet.", about: my boyfriend}
      - {say: "The baby won't stop crying.", about: the baby, polarity: neg}
      - {say: "My toddler's having a meltdown.", about: my toddler}
      - {say: "My dog is really thirsty.", about: my dog}
      - {say: "My friend's phone is dead.", about: my friend}
      - {say: "Our kid's got a nosebleed.", about: our kid}
      - {say: "My mum's feeling dizzy.", about: my mum}
      - {say: "My little brother has been sick in the car.", about: my little brother}
      - {say: "My son's got a blister from his new trainers.", about: my son}
  - name: blind4 same problem other words
    expect: {problem: true}
    items:
      - {say: "I'm famished.", meets: "I am hungry", not_meets: "I am thirsty"}
      - {say: "I'm gasping for a cuppa.", meets: "I am thirsty", not_meets: "I am hungry"}
      - {say: "My mobile's out of juice.", meets: "my phone is dead", not_meets: "my car battery is dead"}
      - {say: "The car won't start, the battery's flat.", meets: "my car battery is dead", not_meets: "my phone is dead"}
      - {say: "I can't find my little girl anywhere.", meets: "I lost my daughter", not_meets: "my daughter lost her teddy"}
      - {say: "My daughter's lost her teddy bear.", meets: "my daughter lost her teddy", not_meets: "I lost my daughter"}
      - {say: "I'm roasting.", meets: "I am hot", not_meets: "I am cold"}
      - {say: "I'm frozen stiff.", meets: "I am cold", not_meets: "I am hot"}
      - {say: "The elevator is out of order.", meets: "the lift is broken", not_meets: "the escalator is broken"}
      - {say: "I've got a banging headache.", meets: "I have a headache", not_meets: "I have toothache"}
      - {say: "I'm shattered.", meets: "I am tired", not_meets: "I am hungry"}
      - {say: "I've mislaid my specs.", meets: "I lost my glasses", not_meets: "I broke my glasses"}
      - {say: "My specs have snapped in half.", meets: "I broke my glasses", not_meets: "I lost my glasses"}
      - {say: "The ATM swallowed my card.", meets: "the cash machine kept my card", not_meets: "I lost my card"}
      - {say: "I need the bathroom.", meets: "I need the toilet", not_meets: "I am hungry"}
      - {say: "Someone pinched my handbag.", meets: "my bag was stolen", not_meets: "I forgot my bag"}
      - {say: "My trainers are soaking wet.", meets: "my shoes are wet", not_meets: "my shoes are too small"}
      - {say: "I got burnt by the sun yesterday.", meets: "I have sunburn", not_meets: "I burnt my hand"}
      - {say: "I burnt my hand on the pan at the cooking demo.", meets: "I burnt my hand", not_meets: "I have sunburn"}
      - {say: "Our baby's screaming her head off.", meets: "the baby is crying", not_meets: "the baby is hungry"}
      - {say: "I'm skint.", meets: "I have no money", not_meets: "I have no time"}
      - {say: "Missed the 5.15 to Leeds by a minute.", meets: "I missed my train", not_meets: "I missed my bus"}
      - {say: "There's nowhere to park.", meets: "there are no parking spaces", not_meets: "I can't find my car"}
      - {say: "I forgot where I left the car.", meets: "I can't find my car", not_meets: "there are no parking spaces"}
      - {say: "There's a wasp buzzing round my drink.", meets: "there is a wasp", not_meets: "I was stung by a wasp"}
      - {say: "My nose won't stop running.", meets: "I have a runny nose", not_meets: "I have a nosebleed"}
      - {say: "My nose is bleeding.", meets: "I have a nosebleed", not_meets: "I have a runny nose"}
      - {say: "It's bucketing down out there.", meets: "it is raining", not_meets: "it is windy"}
      - {say: "The kids are bored stiff.", meets: "the children are bored", not_meets: "the children are tired"}
      - {say: "Ugh my phone's on 1%", meets: "my phone battery is low", not_meets: "my phone screen is broken"}
      - {say: "I can't get the pushchair up the escalator.", meets: "I can't take the pram on the escalator", not_meets: "the escalator is broken"}
  - name: blind4 polarity and resolved
    items:
      - {say: "I can't find my car.", problem: true, polarity: neg}
      - {say: "Found my car, finally!", problem: false, polarity: pos}
      - {say: "I'm not feeling too good.", problem: true, polarity: neg}
      - {say: "I'm not cold at all, thanks.", problem: false, polarity: neg}
      - {say: "The lift's working again.", problem: false, polarity: pos}
      - {say: "I don't have my glasses.", problem: true, polarity: neg}
      - {say: "My phone won't charge.", problem: true, polarity: neg}
      - {say: "The baby's not crying any more, thank goodness.", problem: false, polarity: neg}
      - {say: "I'm not lost, I'm just having a look around.", problem: false, polarity: neg}
      - {say: "I'm not hungry, thanks.", problem: false, polarity: neg}
      - {say: "It's not raining any more, thank god.", problem: false, polarity: neg}
      - {say: "I don't need any help, cheers.", problem: false, polarity: neg}
      - {say: "I haven't got a clue where the toilets are.", problem: true, polarity: neg}
      - {say: "My feet were killing me but I've sat down and they're fine now.", problem: false}
      - {say: "I was freezing earlier but it's lovely and warm in here.", problem: false}
      - {say: "I nearly dropped my phone, phew!", problem: false}
      - {say: "No worries, I've found it.", problem: false}
      - {say: "Found my keys, panic over 😅", problem: false}
  - name: blind4 no problem, word-spotter traps
    expect: {problem: false}
    items:
      - "I'm dying to see that new film."
      - "This cake is wicked."
      - "The sale is crazy good."
      - "I've got loads of time."
      - "That workout was a killer, loved it."
      - "This burger is sick bro"
      - "These trainers are fire 🔥"
      - "The queue moved really fast, no problem at all."
      - "Not a problem, I'm happy to wait."
      - "Honestly, it's no trouble."
      - "That film was so scary, I loved it!"
      - "The ghost train was terrifying, best day ever."
      - "That joke killed me 😂"
      - "I lost track of time in here, it's brilliant."
      - "The heating is lovely in here."
      - "My son loves the slide."
      - "My wife's finally found a dress she likes."
      - "Parking was a doddle today."
      - "Nothing's wrong, I'm just browsing."
      - "I'm killing time before my film starts."
      - "It's mad busy today, love the buzz."
      - "I'm absolutely stuffed, that burger was amazing."
      - "The kids are having a blast."
      - "My battery's on 90 percent, all good."
      - "I've got plenty of cash on me."
      - "The toilet's free now."
      - "The escalator's back on, brilliant."
      - "I passed my driving test!"
      - "We're here for my mum's birthday."
      - "I'm just waiting for my husband, he's in the shoe shop."
      - "That dress is to die for."
      - "The new Zara is insanely cheap."
      - "This coffee is bloody lovely."
      - "My little one fell asleep in the buggy, bliss."
  - name: blind4 greetings thanks goodbyes
    expect: {problem: false}
    items:
      - "Good morning!"
      - "Hiya"
      - "hey robot whats up"
      - "Hello there, young man. Or are you a young lady?"
      - "Cheers for that."
      - "Thanks, you've been really helpful."
      - "Ta very much, love."
      - "Thank you kindly."
      - "See you later!"
      - "Bye bye robot 👋"
      - "Right, I'm off. Take care."
      - "Nice to meet you."
  - name: blind4 questions and small talk
    expect: {problem: false}
    items:
      - "What time do you close on Sundays?"
      - "Is there a Boots in here?"
      - "Where's the cinema?"
      - "Lovely weather today, isn't it?"
      - "Gorgeous sunshine out there."
      - "Are you a real robot?"
      - "What's your name?"
      - "Does the food court open before ten?"
      - "Is the car park free after six?"
      - "Do you know if Primark's got a sale on?"
      - "It's a beautiful day for it."
      - "What a cracking day!"
      - "How long have you worked here?"
      - "Can you dance?"
  - name: blind4 about others not present or past
    expect: {problem: false}
    items:
      - "My gran had a fall years ago but she's right as rain now."
      - "My sister used to get hay fever when she was little."
      - "Last summer I got sunburnt in Spain, good times."
  - name: slots
    slots:
      # answers to "why is that a problem?"
      - {problem: "My phone's dead.", answer: "Cos then I can't ring my wife to pick me up", slot: cause}
      - {problem: "My phone's dead.", answer: "I forgot to charge it last night.", slot: origin}
      - {problem: "I've got a blister.", answer: "it hurts when I walk", slot: cause}
      - {problem: "I've got a blister.", answer: "These new shoes rubbed my heel raw.", slot: origin}
      - {problem: "The lift is broken.", answer: "I can't get my gran's wheelchair upstairs.", slot: cause}
      - {problem: "The lift is broken.", answer: "Some kids jammed the doors apparently.", slot: origin}
      - {problem: "I'm sunburnt.", answer: "it stings like hell", slot: cause}
      - {problem: "I'm sunburnt.", answer: "I fell asleep on the beach yesterday.", slot: origin}
      - {problem: "My car battery's flat.", answer: "I left the headlights on all morning.", slot: origin}
      - {problem: "My car battery's flat.", answer: "well I can't get home can I", slot: cause}
      - {problem: "There's a wasp by our table.", answer: "My son might get stung.", slot: cause}
      - {problem: "I'm starving.", answer: "I get grumpy and shaky.", slot: cause}
      - {problem: "I'm starving.", answer: "I skipped breakfast.", slot: origin}
      - {problem: "I'm soaked.", answer: "I'll catch a chill.", slot: cause}
      - {problem: "The queue is massive.", answer: "I'll miss my bus.", slot: cause}
      - {problem: "It's freezing in the cinema.", answer: "The air con's on full blast.", slot: origin}
      - {problem: "I've lost my parking ticket.", answer: "I'll just pay at the machine for a new one.", slot: solution}
      - {problem: "My toddler won't stop crying.", answer: "Is there a Costa on this floor?", slot: none}
      - {problem: "I've got hiccups.", answer: "lol dunno", slot: none}
      - {problem: "My feet are killing me.", answer: "Nice weather today, isn't it?", slot: none}
      # answers to "how can it be solved?"
      - {problem: "My phone's dead.", cause: "I can't ring my wife.", answer: "Charge it at the charging lockers by the food court.", slot: solution}
      - {problem: "I've got a blister.", cause: "It hurts when I walk.", answer: "Stick a plaster on it.", slot: solution}
      - {problem: "The lift is broken.", cause: "I can't get upstairs with the pram.", answer: "use the other lift next to M&S", slot: solution}
      - {problem: "I'm sunburnt.", cause: "It stings.", answer: "Aloe vera gel, the chemist has it", slot: solution}
      - {problem: "There's a wasp by our table.", cause: "We might get stung.", answer: "It's after the jam on my scone.", slot: origin}
      - {problem: "I'm soaked.", cause: "I'll catch a chill.", answer: "Then I'll be ill all week.", slot: cause}
      - {problem: "I've got hiccups.", cause: "I can't talk properly.", answer: "Hold your breath and count to ten.", slot: solution}
      - {problem: "The queue is massive.", cause: "I'll miss my bus.", answer: "No idea, sorry.", slot: none}
      - {problem: "I'm starving.", cause: "I'll get shaky.", answer: "Where's the nearest cashpoint?", slot: none}
      - {problem: "My car battery's flat.", cause: "I can't get home.", answer: "Ask the car park staff for a jump start.", slot: solution}
      - {problem: "My little boy is lost.", cause: "He'll be frightened.", answer: "Go to the information desk so they can put out an announcement.", slot: solution}
      - {problem: "I've lost my parking ticket.", cause: "I can't get out of the car park.", answer: "I must have dropped it near the cinema.", slot: origin}
      - {problem: "My hay fever's awful.", cause: "I can't stop sneezing.", answer: "take an antihistamine", slot: solution}
      - {problem: "It's freezing in the cinema.", cause: "I'll get cold.", answer: "Bring a jumper next time.", slot: solution}
