# Blind language evaluation set (blind5), written on 23 December 2026 without reading the robot's
# code, lexicons, dialogue suites or other eval files: only the product background, the suite format
# and the item format.
# Utterances as mall visitors say them: food court, cinema, car park, shops, toilets, kids, elderly
# parents, pets, weather at the entrance, health niggles, tech and payments, lost things, queues,
# noise, crowds, access with wheelchairs and prams, allergies, clothes and shoes. British and
# American, young and old, terse and chatty, typos, missing apostrophes, slang, interjections and
# emoji; about 40% of the items state no problem (good news, compliments, questions, small talk,
# trouble that is over or averted, trouble of someone absent or long ago, figurative words,
# negated trouble). Same item format as language.yaml:
#   say, problem (true/false), meets, not_meets, polarity (pos/neg), about; section `slots` holds
#   slot tests {problem, cause?, answer, slot: cause|origin|solution|none}.
sections:
  - name: blind5 food court
    expect: {problem: true}
    items:
      - "ugh the queue at the noodle place is massive and my lunch break's nearly over"
      - "I've burnt my tongue on this soup, owww"
      - "Theres literally no free tables anywhere in the food court"
      - "my chips have gone stone cold while I was waiting for my husband"
      - "They got my order wrong, I asked for no onions and it's covered in them"
      - "this coffee tastes like dishwater tbh"
      - "I bit into my sandwich and I think I've chipped a tooth"
      - "Can't find a high chair anywhere and the baby's getting wriggly"
      - "someone's nicked our table while we went for sauce 😤"
      - "I've got gravy all down my new white trainers"

  - name: blind5 health niggles
    expect: {problem: true}
    items:
      - "My knee's playing up again, these stairs are a nightmare"
      - "Feeling a bit dizzy tbh, might need to sit down"
      - "I've been sneezing my head off since I walked in"
      - "I feel proper sick, I think it was that kebab"
      - "My hands are so dry they're cracking and bleeding"
      - "I'm knackered, been on my feet since nine this morning"
      - "Got a paper cut off the gift wrap and it stings like mad"
      - "my eyes are itchy and watering like crazy"
      - "I've got a stitch from running for the bus"
      - "I think I've pulled something in my neck carrying the shopping"

  - name: blind5 tech and payments
    expect: {problem: true}
    items:
      - "my contactless isnt working on anything today"
      - "The wifi here keeps dropping out every two minutes"
      - "My earbuds died halfway through my podcast"
      - "I can't log into the mall app, it keeps saying my password's wrong"
      - "The cash machine's eaten my card!!"
      - "I've got no coins and the parking meter only takes cash"
      - "my gift card says zero balance but I've never even used it"
      - "The self checkout keeps saying unexpected item in bagging area 🙄"
      - "I've been charged twice for the same jumper"
      - "my smartwatch wont connect to my phone anymore"

  - name: blind5 lost things, shops, clothes, toilets
    expect: {problem: true}
    items:
      - "I've lost my keys somewhere between the chemist and the car park"
      - "Has anyone handed in a purse? I can't find mine anywhere"
      - "i left all my shopping bags on the bus like an idiot"
      - "I can't remember which level I parked on"
      - "We've lost the dog's lead somewhere"
      - "The heel's just snapped off my boot"
      - "These jeans don't fit and I've lost the receipt"
      - "They haven't got my size in anything, it's so frustrating"
      - "The fitting room queue is like twenty minutes long"
      - "the shop shuts in five minutes and I still haven't found a present for my wife"
      - "I love this shop but the changing rooms are absolutely filthy"
      - "The film was brilliant but I've left my scarf in screen 4"
      - "Not being funny, but there's no loo roll in the ladies"
      - "The toilets on this floor are closed and I'm desperate"
      - "There's no baby changing in the mens toilets, where am I meant to change him?"

  - name: blind5 weather, crowds, noise, access
    expect: {problem: true}
    items:
      - "It's chucking it down out there and I've got no brolly"
      - "So windy at the entrance my hat blew right off"
      - "Its boiling in here, is the air con broken or what"
      - "The music in this shop is way too loud"
      - "I got caught in the rain and I'm soaked to the skin"
      - "My glasses steam up every time I come in from the cold"
      - "The lift's out of order and I'm in a wheelchair"
      - "There's no ramp into the cafe so I can't get the pram in"
      - "Someone keeps kicking the back of my seat in the cinema"
      - "i think maybe i've lost my cinema ticket?? it was in my coat"

  - name: blind5 companions
    expect: {problem: true}
    items:
      - {say: "My husband's feeling faint, he hasn't eaten since breakfast", about: my husband}
      - {say: "Our little one's screaming the place down, she's overtired", about: our little one}
      - {say: "My mum can't manage the stairs and the lift's broken", about: my mum}
      - {say: "the dog's panting like mad, he's way too hot", about: the dog}
      - {say: "My nan's hearing aid has stopped working", about: my nan}
      - {say: "my boyfriend's got a nosebleed and it won't stop", about: my boyfriend}
      - {say: "My daughter's got a peanut allergy and everything here has nuts in it", about: my daughter}
      - {say: "my dad's wheelchair won't fit through the door of the shop", about: my dad}
      - {say: "The twins are bored out of their minds", about: the twins}
      - {say: "My grandad's wandered off again, he's got dementia", about: my grandad}
      - {say: "my wife's twisted her ankle on the steps outside", about: my wife}
      - {say: "My sister's been stung by a wasp by the bins", about: my sister}
      - {say: "my son's got chewing gum stuck in his hair lol", about: my son}
      - {say: "Me mam's feet have swelled up from all the walking", about: me mam}
      - {say: "The kids are starving and the food court's heaving", about: the kids}
      - {say: "Our puppy's been sick in the car", about: our puppy}

  - name: blind5 polarity and resolved
    items:
      - {say: "I can't find the baby wipes anywhere", problem: true, polarity: neg}
      - {say: "Oh found the wipes, they were under the pram", problem: false, polarity: pos}
      - {say: "The hand dryer doesn't work", problem: true, polarity: neg}
      - {say: "I'm not hungry at all, ta", problem: false, polarity: neg}
      - {say: "My ankle doesn't hurt anymore", problem: false, polarity: neg}
      - {say: "My ankle really hurts", problem: true, polarity: pos}
      - {say: "I never got my change back from the till", problem: true, polarity: neg}
      - {say: "The card machine's working fine now", problem: false, polarity: pos}
      - {say: "It isn't raining any more, thank god", problem: false, polarity: neg}
      - {say: "I haven't got a clue where the cinema is", problem: true, polarity: neg}
      - {say: "My daughter won't eat anything on this menu", problem: true, polarity: neg}
      - {say: "Don't worry, I'm not lost, just having a look around", problem: false, polarity: neg}
      - {say: "We got a table by the window, lovely", problem: false, polarity: pos}
      - {say: "The baby's not slept a wink all day", problem: true, polarity: neg}
      - {say: "I've got no change for the trolley", problem: true, polarity: neg}
      - {say: "We made it just in time for the film", problem: false, polarity: pos}
      - {say: "My back is aching", problem: true, polarity: pos}

  - name: blind5 same problem other words
    expect: {problem: true}
    items:
      - {say: "my feet are killing me in these heels", meets: "my feet hurt", not_meets: "my feet are cold"}
      - {say: "Brrr, my feet are like blocks of ice", meets: "my feet are cold", not_meets: "my feet hurt"}
      - {say: "I've got a banging headache", meets: "I have a headache", not_meets: "I have a toothache"}
      - {say: "This tooth's been throbbing all morning", meets: "I have a toothache", not_meets: "I have a headache"}
      - {say: "I'm bursting for the loo", meets: "I need the toilet", not_meets: "I need a drink"}
      - {say: "My phone's on 2% and my train ticket's on it", meets: "my phone battery is almost empty", not_meets: "my phone screen is broken"}
      - {say: "Smashed my phone screen on the escalator 😭", meets: "my phone screen is broken", not_meets: "my phone battery is almost empty"}
      - {say: "I can't find the way out, this place is a maze", meets: "I am lost", not_meets: "I lost my keys"}
      - {say: "Where the hell are my keys, I've lost them", meets: "I lost my keys", not_meets: "I am lost"}
      - {say: "My little lad's burning up, he's got a temperature", meets: "my son has a fever", not_meets: "my son has a rash"}
      - {say: "My boy's come out in a rash all over his arms", meets: "my son has a rash", not_meets: "my son has a fever"}
      - {say: "I feel like I'm gonna throw up", meets: "I feel sick", not_meets: "I feel tired"}
      - {say: "I'm shattered, I could sleep on this bench", meets: "I am tired", not_meets: "I feel sick"}
      - {say: "the baby just won't stop crying", meets: "my baby is crying", not_meets: "my baby is hungry"}
      - {say: "Bub's starving, she wants her bottle now", meets: "my baby is hungry", not_meets: "my baby is crying"}
      - {say: "I'm sweating buckets, it's like a sauna in here", meets: "it is too hot in here", not_meets: "it is too cold in here"}
      - {say: "the air con is blasting, it's like the Arctic in this shop", meets: "it is too cold in here", not_meets: "it is too hot in here"}
      - {say: "it's so loud in here I can't hear myself think", meets: "it is too noisy", not_meets: "it is too crowded"}
      - {say: "it's rammed, you can't move for people", meets: "it is too crowded", not_meets: "it is too noisy"}
      - {say: "My card keeps getting declined", meets: "my card does not work", not_meets: "I lost my card"}
      - {say: "I think I've dropped my bank card somewhere", meets: "I lost my card", not_meets: "my card does not work"}
      - {say: "I can't get a single bar of signal in here", meets: "I have no phone signal", not_meets: "the wifi does not work"}
      - {say: "wifi's down again ffs", meets: "the wifi does not work", not_meets: "I have no phone signal"}
      - {say: "My hay fever's going mental today", meets: "I have hay fever", not_meets: "I have a cold"}
      - {say: "I've caught a stinking cold, my nose won't stop running", meets: "I have a cold", not_meets: "I am cold"}
      - {say: "I'm frozen stiff, should've brought a jumper", meets: "I am cold", not_meets: "I have a cold"}
      - {say: "My back's in bits from carrying all these bags", meets: "my back hurts", not_meets: "my knee hurts"}
      - {say: "My knee's giving me gyp on these stairs", meets: "my knee hurts", not_meets: "my back hurts"}
      - {say: "These bags weigh a ton, my arms are dropping off", meets: "my bags are too heavy", not_meets: "my bag is broken"}
      - {say: "The handle's snapped on my shopping bag", meets: "my bag is broken", not_meets: "my bags are too heavy"}
      - {say: "These trousers are way too tight round the waist", meets: "my trousers are too small", not_meets: "my trousers are too long"}
      - {say: "these jeans are miles too long, they drag on the floor", meets: "my trousers are too long", not_meets: "my trousers are too small"}
      - {say: "My mum can't walk very far anymore", meets: "my mother cannot walk far", not_meets: "my mother cannot see well"}
      - {say: "Me mum can't read the signs, her eyesight's going", meets: "my mother cannot see well", not_meets: "my mother cannot walk far"}
      - {say: "the dog's desperate for a wee", meets: "my dog needs to pee", not_meets: "my dog is thirsty"}
      - {say: "The pup's tongue is hanging out, he needs a drink", meets: "my dog is thirsty", not_meets: "my dog needs to pee"}
      - {say: "there's a massive grease stain on my new top", meets: "my top is stained", not_meets: "my top is torn"}
      - {say: "Ripped my sleeve on the door handle, great", meets: "my top is torn", not_meets: "my top is stained"}
      - {say: "Just missed the last bus home by a minute", meets: "I missed my bus", not_meets: "my bus is late"}
      - {say: "The bus is running forty minutes late again", meets: "my bus is late", not_meets: "I missed my bus"}
      - {say: "The cinema's sold out for the film we came to see", meets: "the film is sold out", not_meets: "we are late for the film"}
      - {say: "we're late, the film's already started", meets: "we are late for the film", not_meets: "the film is sold out"}
      - {say: "I've got a splinter in my finger off the bench", meets: "I have a splinter", not_meets: "I cut my finger"}
      - {say: "Sliced my finger open on the packaging", meets: "I cut my finger", not_meets: "I have a splinter"}
      - {say: "My lips are so chapped they hurt", meets: "my lips are dry", not_meets: "my lips are swollen"}
      - {say: "I think I'm having a reaction, my lips have all puffed up", meets: "my lips are swollen", not_meets: "my lips are dry"}
      - {say: "The toilet in the disabled loo is blocked", meets: "the toilet is blocked", not_meets: "the toilets are closed"}
      - {say: "All the loos on this floor are shut for cleaning", meets: "the toilets are closed", not_meets: "the toilet is blocked"}
      - {say: "I've been driving round for ages and can't find a parking space", meets: "there is no parking space", not_meets: "I can't find my car"}
      - {say: "I've had hiccups for twenty minutes and they won't stop", meets: "I have hiccups", not_meets: "I have a cough"}
      - {say: "this cough's driving me mad", meets: "I have a cough", not_meets: "I have hiccups"}
      - {say: "Got sunburnt at the weekend and my shoulders are on fire", meets: "I am sunburnt", not_meets: "I am too hot"}

  - name: blind5 no problem, good news
    expect: {problem: false}
    items:
      - "Got the last pair of these boots in my size!! 🎉"
      - "yay they had my coffee ready in like two minutes"
      - "My sister's just had her baby, I'm an auntie!"
      - "We've just won a voucher in the raffle by the fountain"
      - "Everything in the sale is half price, I'm made up"
      - "Got a full refund no questions asked, brilliant"
      - "my lad scored two goals at football this morning, so proud"
      - "These new trainers are sooo comfy"
      - "Just got engaged 💍😭"
      - "Passed my driving test yesterday!"

  - name: blind5 no problem, compliments
    expect: {problem: false}
    items:
      - "You're a very helpful robot, you know that"
      - "love your little screen face"
      - "This place is always so clean"
      - "The lady in the shoe shop was lovely"
      - "cool robot 😎"
      - "The new food court looks gorgeous"
      - "you're smarter than my husband lol"
      - "Great service in the phone shop today, ten out of ten"

  - name: blind5 no problem, questions
    expect: {problem: false}
    items:
      - "Where's the nearest cash machine?"
      - "What time does the cinema open on Sundays?"
      - "Is there a pharmacy in here?"
      - "do you sell umbrellas"
      - "Which floor's the Apple store on?"
      - "Are dogs allowed in the shopping centre?"
      - "How much is it to park for three hours?"
      - "What's your name, robot?"
      - "Is the ice rink open today?"
      - "Do you know if there's a sale on in Next?"

  - name: blind5 no problem, small talk
    expect: {problem: false}
    items:
      - "Hiya!"
      - "Morning! How are you today?"
      - "Just browsing really"
      - "I'm waiting for my wife, she's in the changing rooms"
      - "lovely day out there innit"
      - "We come here every Saturday"
      - "What are you up to?"
      - "See ya later 👋"
      - "We're off to the cinema with the kids"

  - name: blind5 no problem, trouble over or averted
    expect: {problem: false}
    items:
      - "I thought I'd lost my purse but it was in my other bag the whole time"
      - "My headache's gone now, that paracetamol did the trick"
      - "We nearly missed the bus but the driver waited for us"
      - "They've fixed the leak by the entrance at last"
      - "Phew, the card went through on the second go"
      - "Our son wandered off for a minute but security found him straight away"
      - "my cold's finally cleared up"
      - "Had a flat tyre this morning but the AA sorted it"
      - "The queue was mad earlier but it's died down now"
      - "I almost slipped on the wet floor, but I'm fine"
      - "Got soaked on the way in but I've dried off now"

  - name: blind5 no problem, someone absent or long ago
    expect: {problem: false}
    items:
      - "My cousin in Australia had a bushfire near her house last year"
      - "When I was a kid I broke my arm falling off a swing"
      - "Back in the nineties this whole place flooded"
      - "My brother's forever losing his keys, he's hopeless"
      - "A friend of mine got food poisoning in Spain years ago"
      - "My grandad used to have terrible gout"
      - "In the book I'm reading the hero gets shipwrecked"
      - "My old boss was a nightmare but I left that job ages ago"
      - "My neighbour's cat got stuck up a tree last week, the fire brigade got it down"

  - name: blind5 no problem, figurative trouble words
    expect: {problem: false}
    items:
      - "This song is fire 🔥"
      - "I'm dead 😂 did you see that kid's face"
      - "these burgers are sick bro"
      - "That film was an absolute killer"
      - "I'm dying to try the new bubble tea place"
      - "The deals in here are insane"
      - "That ride in the fun zone was mental, loved it"
      - "lol I'm crying, my son just tried to hug you"
      - "These brownies are to die for"
      - "Her new trainers are the bomb"
      - "That comedian absolutely killed it last night"
      - "This milkshake is freezing cold, perfect"
      - "My daughter's outfit is a total knockout"

  - name: blind5 no problem, negated trouble
    expect: {problem: false}
    items:
      - "Not cold at all in here, it's lovely and cosy"
      - "No, nothing's wrong, thanks for asking"
      - "My feet don't hurt one bit in these new shoes"
      - "we're not lost, just having a wander"
      - "nah im fine mate"
      - "The kids aren't bored for once, they love the play area"
      - "It's not too busy today, nice"
      - "My phone isn't dead, I just switched it off for the film"
      - "I don't need any help, cheers"

  - name: slots
    slots:
      # answers to "why is that a problem?": what it leads to
      - {problem: "The escalator's broken.", answer: "I can't get the pram up to the first floor", slot: cause}
      - {problem: "I've lost my keys.", answer: "well I wont be able to get in the house will I", slot: cause}
      - {problem: "It's chucking it down outside.", answer: "I'll get drenched walking to the bus stop", slot: cause}
      - {problem: "My card keeps getting declined.", answer: "cos I cant pay for the shopping", slot: cause}
      - {problem: "The baby won't stop crying.", answer: "everyone's staring at us and she's getting really worked up", slot: cause}
      - {problem: "My trainers are pinching.", answer: "my toes go numb after ten minutes", slot: cause}
      - {problem: "It's too loud in here.", answer: "It gives me a headache", slot: cause}
      - {problem: "I have hay fever.", answer: "i cant stop sneezing and my eyes stream", slot: cause}
      - {problem: "The dog's too hot.", answer: "he could get heatstroke", slot: cause}
      - {problem: "I've got no cash.", answer: "Then I can't pay for the parking.", slot: cause}
      - {problem: "My mum can't walk very far.", answer: "she gets out of breath and has to sit down every few shops", slot: cause}
      - {problem: "My phone screen's smashed.", answer: "I could cut my finger on the glass", slot: cause}
      # answers to "why is that a problem?": where it came from
      - {problem: "I've lost my keys.", answer: "I think they fell out of my pocket when I sat down in the cinema", slot: origin}
      - {problem: "My card keeps getting declined.", answer: "because the bank blocked it after I bought stuff abroad", slot: origin}
      - {problem: "The baby won't stop crying.", answer: "She's teething, poor thing", slot: origin}
      - {problem: "My back hurts.", answer: "From lugging all these bags round all morning", slot: origin}
      - {problem: "I feel sick.", answer: "must've been that dodgy prawn sandwich", slot: origin}
      - {problem: "It's too loud in here.", answer: "they've got a band playing by the fountain", slot: origin}
      - {problem: "My phone screen's smashed.", answer: "dropped it on the escalator didn't I", slot: origin}
      - {problem: "I'm knackered.", answer: "Was up all night with the baby", slot: origin}
      - {problem: "I've got a headache.", answer: "I haven't had any water all day", slot: origin}
      - {problem: "My top's stained.", answer: "the kid next to me flicked ketchup everywhere", slot: origin}
      # answers to "how?" (the cause is known)
      - {problem: "The escalator's broken.", cause: "I can't get the pram upstairs", answer: "Use the lift by the car park entrance", slot: solution}
      - {problem: "I've lost my keys.", cause: "I can't get into my house", answer: "ask at the security desk, people hand stuff in there", slot: solution}
      - {problem: "It's raining.", cause: "I will get wet", answer: "buy one of them cheap ponchos from the pound shop", slot: solution}
      - {problem: "My card keeps getting declined.", cause: "I can't pay", answer: "Ring your bank and ask them to unblock it", slot: solution}
      - {problem: "The baby's teething.", cause: "she cries all the time", answer: "get some teething gel from the chemist", slot: solution}
      - {problem: "My feet hurt.", cause: "I can't walk round the shops", answer: "by sitting on the benches by the fountain for a bit", slot: solution}
      - {problem: "I have hay fever.", cause: "I keep sneezing", answer: "take an antihistamine, the pharmacy downstairs sells them", slot: solution}
      - {problem: "The dog's too hot.", cause: "he could get heatstroke", answer: "Give him some water and keep him in the shade", slot: solution}
      - {problem: "My tights are laddered.", cause: "I look a mess", answer: "dab a bit of clear nail varnish on it so it stops running", slot: solution}
      - {problem: "I've got no cash.", cause: "I can't pay for parking", answer: "There's a cash machine next to the supermarket, use that", slot: solution}
      # nothing may be stored
      - {problem: "I've lost my keys.", answer: "no idea tbh", slot: none}
      - {problem: "It's too loud in here.", answer: "lol whatever", slot: none}
      - {problem: "I feel sick.", answer: "why do you care, you're a robot", slot: none}
      - {problem: "The baby won't stop crying.", cause: "everyone's staring", answer: "Dunno, I wish I knew", slot: none}
      - {problem: "The baby won't stop crying.", cause: "she's keeping everyone awake", answer: "give her a drop of whisky, works every time", slot: none}
      - {problem: "My mum can't walk very far.", cause: "she gets tired", answer: "just leave the old bag at home", slot: none}
      - {problem: "I've lost my keys.", cause: "I can't get in", answer: "call my mate Dave on 07700 900123, he picks locks", slot: none}
      - {problem: "The dog's too hot.", cause: "he might get heatstroke", answer: "Anyway, where's the nearest Greggs?", slot: none}
      - {problem: "My card keeps getting declined.", cause: "I can't pay", answer: "just nick the stuff lol", slot: none}
      - {problem: "It's raining.", cause: "I'll get wet", answer: "Become a fish 🐟😂", slot: none}
      - {problem: "My phone screen's smashed.", cause: "I could cut myself", answer: "hmm not sure really", slot: none}
      - {problem: "I'm knackered.", cause: "I can't concentrate", answer: "take a handful of my nan's sleeping pills", slot: none}
