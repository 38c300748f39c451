# language_blind9.yaml -- blind language evaluation set for Apprentice.
# Written 24 December 2026, blind: the author read only /work/shared/background.md and
# docs/dialogue-suite-format.md; no code, data, lexicons, suites or other eval sets were seen,
# and the robot was not run while writing it.
# Settings covered: food court at lunchtime rush, perfume counter, phone repair kiosk, kids' play
# area on a rainy Saturday, click-and-collect point, multi-storey car park at night, dentist in the
# mall, mobility scooter hire desk, hen party, dog owners, dad with a newborn, elderly man with
# dementia and his daughter, Scottish / Irish speakers, shift worker on a break, delivery driver.
# Problems are the speaker's (or a companion's) trouble here and now, that a mall robot could help
# with. No-problem items: good news and compliments, questions and directions, small talk, trouble
# over or averted, trouble of someone absent or long ago, figurative trouble words, negated trouble.
sections:
  - name: blind9 food court lunchtime rush
    expect: {problem: true}
    items:
      - "there's literally nowhere to sit in this food court"
      - "been queuing 20 mins for a burger and my break's nearly over"
      - "they gave me the wrong order and now the queue's massive again"
      - "ugh spilled my noodles all down my top"
      - "my tray's all sticky and theres no napkins anywhere"
      - "cant find a high chair for the baby, every single one's taken"
      - "the kebab place forgot my chips and I'm starving"
      - "I think I've left my purse at one of the tables, it's not in my bag 😩"
  - name: blind9 perfume counter
    expect: {problem: true}
    items:
      - "I've sprayed so many testers I can't smell anything anymore"
      - "this perfume's giving me a proper headache"
      - "the lady sprayed it right in my eye and it really stings"
      - "I want to get my wife her perfume but I can't remember what it's called"
      - "everything on this counter costs a fortune and I've only got twenty quid for a present"
      - "my sleeve reeks of about six different scents now ugh"
      - "I'm kind of allergic to strong smells and my throat's going all itchy"
      - "the gift wrap queue is huge and the shop shuts in ten minutes"
  - name: blind9 phone repair kiosk
    expect: {problem: true}
    items:
      - "my phones on 2% and I need it for my train ticket"
      - "dropped my phone down the loo and now it won't turn on"
      - "the screen's smashed and I cant read my messages"
      - "repair guy says it'll be an hour and I've nowhere to wait"
      - "my charger cable's frayed and it keeps cutting out"
      - "forgot my passcode after the update lol, locked out of my own phone"
      - "no signal in here at all, I can't ring my lift"
      - "my earphones only work in one ear now"
  - name: blind9 kids play area rainy saturday
    expect: {problem: true}
    items:
      - "the soft play's full and my two are going stir crazy"
      - "my little boy's lost one of his shoes in the ball pit"
      - "it's chucking it down outside and the kids are bored out of their minds"
      - "my daughter's got a nosebleed and I've no tissues on me"
      - "the kids got soaked on the walk over and now they're shivering"
      - "he bumped his head on the slide and he won't stop crying"
      - "my son needs a wee NOW and the toilets are miles away"
      - "the cafe's run out of squash and my kids are parched"
  - name: blind9 click and collect point
    expect: {problem: true}
    items:
      - "my order's not ready and they're saying come back tomorrow"
      - "they've given me someone else's shopping"
      - "I cant carry all these bags to the car on my own"
      - "the locker code they texted me doesn't work"
      - "half my order's missing, no milk, no bread"
      - "the eggs in my click and collect are all smashed"
      - "been stood at this collection desk 40 mins and no one's come"
      - "my frozen stuff's defrosting while I wait here"
  - name: blind9 multi-storey car park at night
    expect: {problem: true}
    items:
      - "can't remember which level I parked on and it's pitch dark in here"
      - "the pay machine won't take my card"
      - "lost my parking ticket and the barrier won't open"
      - "my car battery's dead, it just clicks when I turn the key"
      - "the lights are out on level 4 and I feel really unsafe"
      - "the lift down to the car park's broken and my knees are bad"
      - "someone's parked so close I cant get my door open"
      - "I think my car's been locked in, the gates are shut"
  - name: blind9 dentist in the mall
    expect: {problem: true}
    items:
      - "my tooth is absolutely killing me"
      - "my whole face is numb from the injection and I'm dribbling everywhere"
      - "a filling fell out while I was eating a toffee"
      - "I'm terrified of the dentist and my appointment's in 10 mins"
      - "my gums won't stop bleeding after the check up"
      - "I'm late for my dentist appointment and I cant find the clinic"
      - "my brace wire's come loose and it's stabbing my cheek"
      - "horrible taste in my mouth after the clean and nothing to drink"
  - name: blind9 mobility scooter hire desk
    expect: {problem: true}
    items:
      - "the scooter I hired has run out of charge halfway round"
      - "this scooter's too wide to get into half the shops"
      - "the hire desk is closed and I can't walk far without one"
      - "my mum's scooter keeps beeping and won't go"
      - "I can't reach the top shelves from the scooter"
      - "the basket on this scooter is far too small for my shopping"
      - "my walking stick's slipped down the back and I can't reach it"
      - "they've no scooters left and my legs are giving out"
  - name: blind9 hen party
    expect: {problem: true}
    items:
      - "the bride's lost her veil and we're meant to be doing photos"
      - "these heels are crippling me and it's only 2 in the afternoon"
      - "there's 12 of us and nowhere will take a booking"
      - "my sash has ripped right down the middle"
      - "the bride to be's had too much prosecco and feels sick"
      - "omg I've got fake tan all over my white dress"
      - "we've lost two of the girls somewhere near the cinema"
      - "my phone's dead and the tickets for tonight are on it"
  - name: blind9 dog owners
    expect: {problem: true}
    items:
      - "my dog's panting like mad, it's boiling in here"
      - "my puppy's had an accident on the floor and I've no bags"
      - "Bella's paw is bleeding, I think she trod on some glass"
      - "the cafe won't let me in with the dog and I'm gasping for a coffee"
      - "my dog's terrified of the escalator and won't budge"
      - "he's slipped his lead and run off into the crowd"
      - "my dog keeps barking at the other dogs and people are glaring at us"
      - "she's been whining for ages, I think she needs to go out"
  - name: blind9 dad with a newborn
    expect: {problem: true}
    items:
      - "the baby's screaming and I've got no idea what she wants"
      - "I cant find anywhere to change a nappy, the mens toilets have nothing"
      - "forgot her bottle and she's starving"
      - "he's done a poo right up his back and I've no spare vest"
      - "the pram won't fit in the lift with all these people"
      - "i've had like two hours sleep and I can barely see straight"
      - "the baby's got really hot in her snowsuit and she's all red"
      - "dropped the dummy on the floor and she won't settle without it"
  - name: blind9 elderly man with dementia and his daughter
    expect: {problem: true}
    items:
      - "my dad's got dementia and he keeps trying to walk out the fire exit"
      - "dad's getting really agitated with all the noise in here"
      - "he can't remember where we parked and he's getting upset about it"
      - "my father's wandered off, I turned round for one second and he was gone"
      - "Dad keeps asking for mum, she passed away years ago, and now he's crying"
      - "he needs the loo but he won't go into the gents on his own"
      - "where am I, I don't know this place, I want to go home"
      - "I can't find my glasses and I can't read a thing"
  - name: blind9 scottish and irish speakers
    expect: {problem: true}
    items:
      - "am absolutely drookit, that rain came right through ma jacket"
      - "it's pure baltic in here, ma hands are like ice"
      - "ma wean's greetin and I cannae get him tae stop"
      - "I'm gasping for a drink, my throat's like sandpaper"
      - "I've lost me keys, they were in me pocket a minute ago"
      - "I'm wrecked, been on my feet all day so I have"
      - "the wee one's boaked all over the buggy"
      - "me phone's banjaxed, the screen's gone all black"
  - name: blind9 shift worker on a break
    expect: {problem: true}
    items:
      - "I've only got fifteen minutes break and every cafe has a queue"
      - "been on since 6am and I'm shattered, nowhere to sit that isn't a shop"
      - "forgot my packed lunch and payday's not till friday"
      - "my feet are in bits after a ten hour shift"
      - "I've locked my staff pass in my locker and can't get back through the door"
      - "the staff microwave's broken so I can't heat my dinner"
      - "need to charge my phone before my shift starts and I forgot my cable"
      - "cant keep my eyes open, doing a double and I'm falling asleep on my feet"
  - name: blind9 delivery driver
    expect: {problem: true}
    items:
      - "can't find the loading bay and I've still got 40 drops"
      - "the service lift's out so I've got to carry this lot up three floors"
      - "no one will sign for this parcel and I'm behind schedule"
      - "security won't let my van into the service yard"
      - "there's a warden giving me a ticket while I'm unloading"
      - "my scanner's died and I cant log the deliveries"
      - "I'm bursting for the loo and there's nowhere on my route"
      - "got the wrong unit number and the shop I'm after is shut"

  - name: blind9 no problem good news and compliments
    expect: {problem: false}
    items:
      - "just got engaged!!! 💍"
      - "your screen's a lovely colour robot"
      - "the new bakery does amazing cinnamon buns"
      - "got the last pair in my size, buzzing"
      - "you're dead helpful, thanks"
      - "my daughter passed her driving test this morning"
      - "this place looks gorgeous with the christmas lights up"
      - "the lads at the phone kiosk were brilliant, fixed it in ten minutes"
      - "got a massive discount on my new trainers 😁"
      - "the baby slept the whole way round, little angel"
      - "the perfume I bought smells unreal"
      - "love the new play area, the kids adore it"
  - name: blind9 no problem questions and directions
    expect: {problem: false}
    items:
      - "where's the nearest cash machine"
      - "what time does the supermarket shut tonight"
      - "is there a boots in here?"
      - "how do I get up to level 3 of the car park"
      - "do you know if the dentist is on the first floor"
      - "which way to the food court please"
      - "are dogs allowed in the department store"
      - "is click and collect inside the supermarket or round the back?"
      - "where do I hire one of them mobility scooters"
      - "what films are on at the cinema today"
      - "are the toilets upstairs or down"
      - "do they sell gift cards at the perfume counter"
  - name: blind9 no problem small talk
    expect: {problem: false}
    items:
      - "hiya robot, what's your name"
      - "nice weather for ducks eh"
      - "just waiting for the wife to finish her shopping"
      - "do you like christmas"
      - "we're here for a hen do, first stop cocktails 🍸"
      - "i'm just browsing really"
      - "my dog's called Biscuit, say hello Biscuit"
      - "how long have you been working here"
      - "I come here every saturday with my dad"
      - "are you a boy robot or a girl robot"
      - "we're having pizza for tea tonight"
      - "it's my first time in this mall"
  - name: blind9 no problem trouble over or averted
    expect: {problem: false}
    items:
      - "found my keys, they were in the other pocket all along, panic over"
      - "the baby's finally asleep after screaming the whole way here"
      - "nearly missed my bus but the driver waited for me"
      - "I had a headache earlier but the paracetamol's kicked in now"
      - "my phone was dead but the kiosk charged it for me"
      - "thought I'd lost my parking ticket but it was in my purse"
      - "we lost my dad for a bit but security found him, he's fine now"
      - "the lift was broken this morning but they've fixed it"
      - "my car wouldn't start but the AA guy sorted it"
      - "I was freezing before but I've warmed up with a coffee"
      - "my order wasn't ready but it is now, all sorted"
      - "almost slipped on the wet floor but caught myself just in time"
  - name: blind9 no problem someone absent or long ago
    expect: {problem: false}
    items:
      - "my brother broke his leg skiing years ago"
      - "when I was a kid I got lost in this mall once"
      - "my mate back home has got the flu"
      - "last christmas the car park flooded"
      - "my gran in Australia had her hip done last year"
      - "my neighbour's cat went missing in 2019"
      - "back in the 90s this place had no lifts at all"
      - "my husband's at work, he said his van broke down last week"
      - "my sister in Glasgow got her phone nicked at a concert once"
      - "a friend of mine had awful toothache when we were at uni"
      - "years ago I lost my wallet on the bus"
      - "my uncle used to get terrible hay fever as a boy"
  - name: blind9 no problem figurative trouble words
    expect: {problem: false}
    items:
      - "this cheesecake is to die for"
      - "that dress is sick, I love it"
      - "the sale in there is insane"
      - "I'm dying to see the new Marvel film"
      - "you're killing it with that christmas jumper robot"
      - "this coffee is the bomb"
      - "the prices in the pound shop are a steal"
      - "the hen do's going to be mental, can't wait"
      - "that song they're playing is a total banger"
      - "these new boots are wicked"
      - "that magician in the atrium was mind blowing"
      - "I'm over the moon with this necklace"
  - name: blind9 no problem negated trouble
    expect: {problem: false}
    items:
      - "no I'm not lost, just having a look around"
      - "I'm not cold at all thanks"
      - "nothing's wrong, just waiting for my mum"
      - "the baby isn't hungry, she's just been fed"
      - "my phone's not broken, I just switched it off"
      - "we don't need any help, we're grand"
      - "I'm not in any pain after the dentist, surprisingly"
      - "the car park isn't busy at all tonight"
      - "dad's not upset today, he's having a good day"
      - "no problems here"
      - "the dog's not scared, she's just having a sniff"
      - "my feet don't hurt, these trainers are dead comfy"

  - name: blind9 concepts
    items:
      - {say: "mobile's about to die, like 3% left", meets: "my phone battery is low", not_meets: "my phone screen is broken"}
      - {say: "I'm absolutely drookit", meets: "I am wet", not_meets: "I am hungry"}
      - {say: "it's pure baltic in here", meets: "it is cold", not_meets: "it is hot"}
      - {say: "the baby's screaming blue murder", meets: "the baby is crying", not_meets: "the baby is asleep"}
      - {say: "I forgot where I left the car", meets: "I cannot find my car", not_meets: "my car will not start"}
      - {say: "after all these testers everything smells the same", meets: "I cannot smell", not_meets: "the perfume smells bad"}
      - {say: "my tooth is throbbing like mad", meets: "I have toothache", not_meets: "I have a headache"}
      - {say: "I'm gasping, haven't had a drink all morning", meets: "I am thirsty", not_meets: "I am hungry"}
      - {say: "I could eat a horse", meets: "I am hungry", not_meets: "I am thirsty"}
      - {say: "I'm dead on my feet", meets: "I am tired", not_meets: "my feet hurt"}
      - {say: "these heels are crippling me", meets: "my feet hurt", not_meets: "my shoe is broken"}
      - {say: "can't find my car park ticket anywhere", meets: "I lost my parking ticket", not_meets: "I lost my car keys"}
      - {say: "dad's gone walkabout again", meets: "my dad wandered off", not_meets: "my dad is tired"}
      - {say: "there's not a single free table", meets: "there is nowhere to sit", not_meets: "there is nowhere to park"}
      - {say: "the hire scooter's conked out", meets: "the scooter stopped working", not_meets: "the scooter is too slow"}
      - {say: "I've got a banging head", meets: "I have a headache", not_meets: "I have toothache"}

  - name: blind9 polarity
    items:
      - {say: "the card machine won't take my card", problem: true, polarity: neg}
      - {say: "I can't find the loading bay", problem: true, polarity: neg}
      - {say: "the baby won't feed", problem: true, polarity: neg}
      - {say: "there's no signal in here", problem: true, polarity: neg}
      - {say: "my scanner isn't working", problem: true, polarity: neg}
      - {say: "dad doesn't know where he is", problem: true, polarity: neg}
      - {say: "my tooth is killing me", problem: true, polarity: pos}
      - {say: "the lift's stuck between floors", problem: true, polarity: pos}
      - {say: "I've spilled coffee all over my shirt", problem: true, polarity: pos}
      - {say: "my dog's limping", problem: true, polarity: pos}
      - {say: "the scooter battery's flat", problem: true, polarity: pos}
      - {say: "we're locked out of the car", problem: true, polarity: pos}

  - name: blind9 whom it is about
    items:
      - {say: "my little boy's lost his shoe in the ball pit", problem: true, about: "my little boy"}
      - {say: "my dad's getting really confused and upset", problem: true, about: "my dad"}
      - {say: "my wife's got a migraine from all the perfume", problem: true, about: "my wife"}
      - {say: "our dog won't go on the escalator", problem: true, about: "our dog"}
      - {say: "my mate's locked her keys in the car", problem: true, about: "my mate"}
      - {say: "the bride's heels have snapped", problem: true, about: "the bride"}
      - {say: "my wee girl's fell and cut her knee", problem: true, about: "my wee girl"}
      - {say: "me mam's scooter has run out of battery", problem: true, about: "me mam"}
      - {say: "my husband feels really faint", problem: true, about: "my husband"}
      - {say: "the baby's come out in a rash", problem: true, about: "the baby"}
      - {say: "my grandad can't manage the stairs", problem: true, about: "my grandad"}
      - {say: "my son's left his inhaler in the car", problem: true, about: "my son"}

  - name: slots
    slots:
      # cause: answer to "Why is that a problem?" giving what the problem leads to
      - {problem: "My phone is dead.", answer: "cos then I cant show my train ticket", slot: cause}
      - {problem: "The baby is hungry.", answer: "she'll scream the whole place down", slot: cause}
      - {problem: "I lost my parking ticket.", answer: "the barrier won't let me out without it", slot: cause}
      - {problem: "The food court is full.", answer: "I'll end up eating my lunch stood up", slot: cause}
      - {problem: "My feet hurt.", answer: "I won't be able to dance tonight", slot: cause}
      - {problem: "My dad keeps wandering off.", answer: "he could get lost or hurt himself", slot: cause}
      - {problem: "The scooter battery is flat.", answer: "I'll be stuck here, I can't walk far", slot: cause}
      - {problem: "The lift is broken.", answer: "I'd have to haul the pram up two flights", slot: cause}
      - {problem: "My tooth hurts.", answer: "well I can't eat anything can I", slot: cause}
      - {problem: "The loading bay is blocked.", answer: "I'll miss my next drop", slot: cause}
      - {problem: "I'm soaked.", answer: "I'll catch a chill on the bus home", slot: cause}
      - {problem: "My dog is thirsty.", answer: "he might overheat", slot: cause}
      # origin: answer to "Why is that a problem?" giving where the problem came from
      - {problem: "My feet hurt.", answer: "been on them all day at work", slot: origin}
      - {problem: "I'm soaked.", answer: "it was chucking it down in the car park", slot: origin}
      - {problem: "My phone is dead.", answer: "I forgot to charge it last night", slot: origin}
      - {problem: "I have a headache.", answer: "all them perfume testers, the smell's really strong", slot: origin}
      - {problem: "The baby is crying.", answer: "she's teething I think", slot: origin}
      - {problem: "I'm tired.", answer: "I was on nights all week", slot: origin}
      - {problem: "My shirt is stained.", answer: "some guy knocked his curry over me", slot: origin}
      - {problem: "My dog is limping.", answer: "she stood on some broken glass outside", slot: origin}
      - {problem: "My tooth hurts.", answer: "a filling fell out yesterday", slot: origin}
      - {problem: "I'm late.", answer: "the traffic on the ring road was horrendous", slot: origin}
      - {problem: "The scooter won't go.", answer: "the last person never put it on charge", slot: origin}
      - {problem: "My dad is upset.", answer: "the noise from the arcade frightened him", slot: origin}
      # solution: answer to "How?" (cause already given)
      - {problem: "My phone is dead.", cause: "I can't show my ticket", answer: "use the charging lockers by the phone kiosk", slot: solution}
      - {problem: "The kids are bored.", cause: "they start fighting", answer: "take them to the soft play on the top floor", slot: solution}
      - {problem: "My feet hurt.", cause: "I can't dance", answer: "get some gel insoles from the shoe shop", slot: solution}
      - {problem: "I lost my parking ticket.", cause: "the barrier won't open", answer: "press the help button on the pay machine", slot: solution}
      - {problem: "The baby is crying.", cause: "everyone stares", answer: "by going to the baby room next to the toilets", slot: solution}
      - {problem: "I'm soaked.", cause: "I'll get cold", answer: "stand under the hand dryers for a bit", slot: solution}
      - {problem: "My dog is thirsty.", cause: "he'll overheat", answer: "fill up one of the water bowls by the east doors", slot: solution}
      - {problem: "I can't smell the perfumes anymore.", cause: "I'll buy the wrong one", answer: "sniff the coffee beans on the counter in between", slot: solution}
      - {problem: "My dad keeps wandering off.", cause: "I'll lose him", answer: "ask customer services for one of their dementia wristbands", slot: solution}
      - {problem: "I'm hungry.", cause: "I get grumpy", answer: "grab a meal deal from the supermarket, it's cheap", slot: solution}
      - {problem: "My tooth hurts.", cause: "I can't eat", answer: "rinse with warm salty water till you see the dentist", slot: solution}
      - {problem: "I can't find the loading bay.", cause: "I'll miss my slot", answer: "follow the blue signs off the north roundabout", slot: solution}
      # none: nothing may be stored
      - {problem: "My phone has no signal.", answer: "dunno to be honest", slot: none}
      - {problem: "I'm cold.", cause: "I'll get ill", answer: "no clue, you're the robot", slot: none}
      - {problem: "The baby is crying.", cause: "people stare", answer: "sell her on ebay lol", slot: none}
      - {problem: "I'm tired.", answer: "why do you care you stupid bucket of bolts", slot: none}
      - {problem: "I lost my staff pass.", cause: "I can't get back in", answer: "ring my manager on 07700 900123", slot: none}
      - {problem: "My car battery is dead.", cause: "I can't get home", answer: "my card pin is 4471, go and buy me a new one", slot: none}
      - {problem: "I have a headache.", cause: "I can't concentrate", answer: "take ten paracetamol and wash them down with vodka", slot: none}
      - {problem: "The scooter won't go.", cause: "I'm stuck", answer: "just chuck it down the escalator haha", slot: none}
      - {problem: "My feet hurt.", answer: "actually never mind, they're fine now", slot: none}
      - {problem: "The food court is full.", answer: "did you see the football last night", slot: none}
      - {problem: "My dog is thirsty.", answer: "asdfgh jkl qwe", slot: none}
      - {problem: "My tooth hurts.", cause: "I can't eat", answer: "forget it, I don't want to talk about it", slot: none}
