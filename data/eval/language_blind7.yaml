# language_blind7.yaml -- blind language evaluation set for Apprentice.
# Written 23 December 2026, blind: the author read only /work/shared/background.md
# (product background and its two example conversations) and
# /work/main/docs/dialogue-suite-format.md. No code, lexicons, tests, data or
# other eval sets were read.
# Covers new settings: cinema, gym/leisure centre, library, pharmacy, barber and
# hairdresser, post office and parcel lockers, self-checkout, phone shop,
# playground and soft play, DIY, pet shop, garden centre, ice rink, bowling,
# food market, charity shops, cash and banking, lifts and stairs, lost and found,
# weather and the car, kids' parties, school run, old people's errands.
# About 40% of the items state no problem (good news, compliments, questions,
# small talk, trouble over or averted, trouble of someone absent or long ago,
# figurative trouble words, negated trouble). Then concept, polarity,
# whom-it-is-about and slot tests.
sections:
  - name: blind7 cinema
    expect: {problem: true}
    items:
      - "ugh the person behind me keeps kicking my seat"
      - "cant see the screen over this guys massive head"
      - "the cinema is absolutely freezing, should've brought a jumper"
      - "our tickets wont scan at the door"
      - "the film's started and we're still stuck in the popcorn queue"
      - "my little girl is scared of the dark in there and wont go in"
      - "sound's way too loud, my ears are ringing"
      - "i spilt my whole drink down my jeans 🙄"
      - "they've sold out of the showing we wanted"
      - "the wife's lost her glasses somewhere in screen 4"
  - name: blind7 gym and leisure centre
    expect: {problem: true}
    items:
      - "the showers at the leisure centre are stone cold again"
      - "my locker key's snapped in the lock"
      - "ive pulled something in my calf on the treadmill"
      - "pool's packed, cant even swim a length"
      - "forgot my towel, im dripping wet"
      - "the vending machine ate my pound coin"
      - "our lad's got a verruca from the changing rooms"
      - "can't get my membership card to work on the turnstile"
      - "im knackered and ive still got to walk home"
      - "the swimming lesson got cancelled and nobody told us"
  - name: blind7 library
    expect: {problem: true}
    items:
      - "the library wifi keeps dropping out"
      - "i've got a fine on my card and can't borrow anything"
      - "the printer's jammed with my CV in it"
      - "cant find a single free desk"
      - "the book I reserved isn't on the shelf"
      - "my library card has expired"
      - "kids screaming in the children's corner, I can't hear myself think"
      - "the self-service return machine won't take my books"
  - name: blind7 pharmacy
    expect: {problem: true}
    items:
      - "the chemist has run out of my inhaler"
      - "my prescription isn't ready and I've been waiting an hour"
      - "i've got a stinking headache"
      - "my nan can't read the tiny writing on her tablets"
      - "the pharmacist says I need a note from my GP and I havent got one"
      - "hay fever's killing me today, eyes are streaming"
      - "my little one's got a temperature"
      - "I feel a bit sick and dizzy"
  - name: blind7 hairdresser and barber
    expect: {problem: true}
    items:
      - "the barber's messed up my fade"
      - "they've dyed my hair orange instead of blonde!!"
      - "no walk-ins today, fully booked"
      - "got hair all down the back of my neck and it itches like mad"
      - "my fringe is way too short now 😭"
      - "our lad won't sit still for his haircut"
  - name: blind7 post office and parcel lockers
    expect: {problem: true}
    items:
      - "the post office queue is out the door"
      - "parcel locker says my code is invalid"
      - "oh no, I've missed the last post"
      - "they wont let me send this parcel without ID"
      - "my parcel's too big for the locker"
      - "the stamp machine's broken"
      - "I don't know how much postage this needs and there's no one to ask"
  - name: blind7 self-checkout
    expect: {problem: true}
    items:
      - "unexpected item in bagging area AGAIN"
      - "the self checkout won't take my card"
      - "it's asking for age approval for paracetamol and no one's coming"
      - "the scanner won't read the barcode on these bananas"
      - "I scanned the milk twice by accident"
      - "the till's run out of receipt paper and I need one"
      - "all the staffed tills are closed and I hate those machines"
  - name: blind7 electronics and phone shop
    expect: {problem: true}
    items:
      - "my phone screen's cracked right across"
      - "my phone is on 1% and I need it for my train ticket"
      - "the shop says my laptop repair will take three weeks"
      - "I can't get any signal in this part of the mall"
      - "my headphones only work in one ear"
      - "forgot my charger and my phone's dying"
      - "the new phone won't transfer my photos"
      - "my dad cant work out his new smartphone"
  - name: blind7 playground and soft play
    expect: {problem: true}
    items:
      - "my daughter's stuck at the top of the climbing frame"
      - "soft play's heaving, there's nowhere to sit"
      - "my little boy lost one of his socks in the ball pit"
      - "the baby's screaming and I can't find a changing room"
      - "the slide's soaking wet from the rain"
      - "some big kids keep knocking the little ones over"
      - "the toddler area is closed for cleaning"
  - name: blind7 DIY store
    expect: {problem: true}
    items:
      - "can't find the right size screws anywhere"
      - "this plank won't fit in my car"
      - "the paint mixing machine's broken"
      - "i've cut my finger on a stanley knife"
      - "no one in this place knows where anything is"
      - "the tile adhesive is too heavy for me to lift"
  - name: blind7 pet shop
    expect: {problem: true}
    items:
      - "the dog's pulling like mad and I can't hold him"
      - "the dog is panting like crazy, it's so hot"
      - "our cat's food has gone out of stock everywhere"
      - "my rabbit's stopped eating"
      - "the dog has weed on the floor, so embarrassing"
      - "they wont let dogs in the food hall and I've got no one to hold him"
  - name: blind7 garden centre
    expect: {problem: true}
    items:
      - "these compost bags are far too heavy"
      - "all my tomato plants have died"
      - "the cafe at the garden centre has stopped serving lunch"
      - "slugs have eaten every single lettuce"
      - "I can't get the trolley through the mud by the plants"
      - "got a thorn stuck in my thumb from the roses"
  - name: blind7 ice rink
    expect: {problem: true}
    items:
      - "I keep falling over on the ice"
      - "these skates are crushing my toes"
      - "my hands are numb from holding the barrier"
      - "our lad's skates are too big and he keeps wobbling"
      - "the ice rink is fully booked till 6"
      - "I've bruised my knee proper bad"
  - name: blind7 bowling alley
    expect: {problem: true}
    items:
      - "the bowling ball's too heavy for my son"
      - "the lane keeps jamming"
      - "these bowling shoes stink"
      - "the scoreboard has wiped our scores"
      - "i keep getting gutter balls and the kids are laughing at me"
  - name: blind7 food market stalls
    expect: {problem: true}
    items:
      - "the street food queue is massive and I'm starving"
      - "the stall only takes cash and I've got none"
      - "I'm allergic to nuts and nobody can tell me what's in this"
      - "no seats anywhere in the food market"
      - "my burrito's gone everywhere, I've got sauce all over me"
      - "the noodles are stone cold"
  - name: blind7 charity shops
    expect: {problem: true}
    items:
      - "the charity shop won't take my bag of clothes today"
      - "nothing in here fits me"
      - "they've got no changing room"
      - "the jacket i want has no price on it"
      - "I can't carry all these books I bought"
  - name: blind7 cash and banking
    expect: {problem: true}
    items:
      - "the cash machine's swallowed my card"
      - "i've been locked out of my banking app"
      - "the bank branch here has closed down and I need to pay a cheque in"
      - "the ATM's out of order"
      - "I've been charged twice for the same thing"
      - "my card got declined at the till, so embarrassing"
      - "I've got no change for the car park machine"
  - name: blind7 lifts and stairs
    expect: {problem: true}
    items:
      - "the lift's broken and I've got the pram"
      - "the escalator is stopped and my knees can't do stairs"
      - "lift's been stuck on floor 3 for ages"
      - "I can't find the lift anywhere"
      - "these stairs are really slippery"
      - "my nan cant manage the stairs"
  - name: blind7 lost and found
    expect: {problem: true}
    items:
      - "I've lost my car keys"
      - "i cant find my son anywhere"
      - "someone's nicked my bike from outside"
      - "my wallet's gone, I think I dropped it in the food court"
      - "our dog has run off"
      - "I lost my little girl's teddy and she won't stop crying"
      - "blimey, my purse isn't in my bag"
  - name: blind7 weather and the car
    expect: {problem: true}
    items:
      - "it's chucking it down and the car's miles away"
      - "im soaked through from the car park"
      - "it's blowing a gale and I can't hold the shopping bags"
      - "my windscreen's iced up"
      - "it's boiling in the car and the air con's broken"
      - "can't remember where I parked"
      - "the car park's full"
      - "I've got a flat tyre in the car park"
      - "i'm freezing, forgot my coat"
  - name: blind7 kids' birthday parties
    expect: {problem: true}
    items:
      - "the birthday cake's got squashed in the bag"
      - "the party venue double-booked our room"
      - "half the kids haven't turned up to the party"
      - "I forgot to buy candles for the cake"
      - "the balloons have all popped in the car"
      - "the entertainer's cancelled an hour before the party"
  - name: blind7 school-run mornings
    expect: {problem: true}
    items:
      - "we're going to be late for school again"
      - "our lad's forgotten his PE kit"
      - "I can't find a parking space near the school"
      - "she's lost her school jumper and it's the third one this term"
      - "my daughter won't put her shoes on and we have to go"
      - "the school bus didn't turn up"
  - name: blind7 old people's errands
    expect: {problem: true}
    items:
      - "my nan can't find her bus pass"
      - "i'm 82 and i cant reach the top shelf"
      - "the print on these labels is too small for me to read"
      - "my hearing aid battery has gone"
      - "grandad's walking stick's gone missing"
      - "I can't work these self-service machines, love"
      - "my legs get tired and there's no benches"
  - name: blind7 no problem good news and compliments
    expect: {problem: false}
    items:
      - "just got the last pair of trainers in my size, buzzing"
      - "the barber did a cracking job today"
      - "that film was amazing, best one this year"
      - "love the new soft play, the kids had a ball"
      - "the pharmacist was so helpful, bless her"
      - "found my keys! they were in my other pocket all along"
      - "we won at bowling 🎳🎉"
      - "the garden centre cafe does the best scones"
      - "my nan had a lovely time at the tea dance"
      - "finally passed my driving test!"
      - "the parcel locker was dead easy to use"
      - "that self checkout was quick for once"
      - "great service at the phone shop, sorted in five minutes"
      - "the dog loved his new squeaky toy"
      - "the ice rink was brilliant fun"
      - "got a lovely coat for a fiver in the charity shop"
      - "the kids' party went perfectly, not a single tantrum"
      - "the new library is gorgeous"
      - "my grandson got into the football team"
      - "the food market has the best tacos ever 😍"
  - name: blind7 no problem questions and directions
    expect: {problem: false}
    items:
      - "where's the nearest cash machine?"
      - "which floor is the cinema on"
      - "do you know if the pharmacy is open on Sundays?"
      - "how do I get to the car park from here"
      - "is there a toilet near the food market?"
      - "what time does the ice rink close?"
      - "where can I buy a birthday card"
      - "is the library upstairs or down?"
      - "can you tell me where the barbers is"
      - "does the pet shop sell fish food?"
      - "which way to the bowling alley mate"
      - "where do I collect my click and collect order"
      - "how much is parking for three hours?"
      - "are dogs allowed in the garden centre?"
      - "whats the wifi password"
      - "do they do gift wrapping anywhere here?"
      - "what time does the post office shut today"
      - "is there a cafe with high chairs?"
      - "where's the nearest bench, love?"
      - "do you sell stamps"
  - name: blind7 no problem small talk
    expect: {problem: false}
    items:
      - "hiya robot 👋"
      - "you're a clever little thing aren't you"
      - "nice day today isn't it"
      - "just killing time while the wife's at the hairdresser"
      - "morning! busy in here today"
      - "what's your name then"
      - "my grandson would love you"
      - "just popping in for a coffee"
      - "do you like working here?"
      - "the christmas lights look lovely this year"
      - "I'm meeting my mate by the fountain at 2"
      - "we come here every saturday"
      - "howdy! y'all have a great mall"
      - "my little girl wants to say hello"
      - "lol you've got a funny voice"
      - "just browsing really"
      - "the dog wants to sniff you, is that ok?"
      - "merry christmas robot!"
  - name: blind7 no problem trouble over or averted
    expect: {problem: false}
    items:
      - "nearly dropped my phone down the stairs but caught it"
      - "thought I'd lost my card but it was in my coat"
      - "the lift was broken this morning but it's fixed now"
      - "I had a headache earlier but the paracetamol sorted it"
      - "we almost missed the film but made it just in time"
      - "the dog slipped his lead but came straight back"
      - "my parcel was delayed but it arrived today"
      - "the rain's stopped now so we're fine"
      - "the cash machine was empty but they've just refilled it"
      - "our lad got lost for a minute but security found him straight away"
      - "nearly slipped on the ice but grabbed the barrier"
      - "the self checkout froze but the lady fixed it"
      - "my card was declined but it went through second time"
      - "the car wouldnt start this morning but my neighbour jump-started it"
      - "phew, thought the cake was squashed but it's fine"
      - "I was freezing earlier but I've warmed up now"
      - "we got a parking space in the end"
      - "my nan's bus pass turned up in her handbag"
      - "the printer jammed but the librarian sorted it in a sec"
      - "almost forgot the PE kit but remembered at the door"
  - name: blind7 no problem someone absent or long ago
    expect: {problem: false}
    items:
      - "my brother in Australia has broken his leg, poor sod"
      - "my neighbour's cat went missing last year"
      - "back in 1985 this whole place flooded"
      - "my sister's flight got cancelled, she's stuck in Spain"
      - "when I was a kid we got lost in here once"
      - "my mate at work got food poisoning last month"
      - "my cousin's wedding had a power cut, years ago now"
      - "years ago I fell off the ice skates and broke my wrist"
      - "my old boss used to lose his keys every day"
      - "the wife's sister can't find a job, she lives up north"
      - "my grandad used to say the buses here were always late"
      - "my friend's dog got ill last summer"
      - "in the 90s this car park was always full"
      - "a lady on the news had her car nicked from here"
      - "my uncle back home can't use his phone, bless him"
  - name: blind7 no problem figurative trouble words
    expect: {problem: false}
    items:
      - "this song is sick"
      - "I'm dying to see the new Marvel film"
      - "that bowling was killer 😂"
      - "these trainers are fire 🔥"
      - "you're killing it, robot"
      - "I could murder a bacon sandwich"
      - "the new barber is wicked"
      - "that ride was insane, proper mental"
      - "I'm dead 💀 that video is hilarious"
      - "this cake is to die for"
      - "the deals in the phone shop are crazy good"
      - "my nan absolutely smashed it at bowling"
      - "that new climbing wall is a beast, loved it"
      - "the kids are bouncing off the walls with excitement"
      - "she's a lifesaver, that pharmacist"
      - "this garden centre is dangerously good for my wallet lol"
  - name: blind7 no problem negated trouble
    expect: {problem: false}
    items:
      - "not cold at all in here"
      - "the queue isn't bad today"
      - "no problems with the lift today"
      - "i'm not lost, just looking around"
      - "the dog's not bothered by the crowds at all"
      - "my phone's not broken, I just turned it off"
      - "nothing wrong with the self checkouts today"
      - "I'm not in any rush"
      - "the stairs aren't a problem for me"
      - "no trouble parking at all this morning"
      - "I'm not hungry yet thanks"
      - "it's not raining, we'll be fine walking to the car"
      - "the kids aren't tired at all"
      - "my back doesn't hurt anymore"
      - "the ice isn't slippery today"
      - "no queue at the post office for once"
  - name: blind7 concepts
    items:
      - {say: "my phone's on 2 percent", meets: "my phone battery is low", not_meets: "my phone screen is broken"}
      - {say: "the elevator is out of order", meets: "the lift is broken", not_meets: "the lift is crowded"}
      - {say: "it's absolutely bucketing down", meets: "it is raining", not_meets: "it is windy"}
      - {say: "cant feel my fingers out here", meets: "my hands are cold", not_meets: "my feet are cold"}
      - {say: "the cashpoint's got no money in it", meets: "the cash machine is empty", not_meets: "I lost my bank card"}
      - {say: "i'm starving", meets: "I am hungry", not_meets: "I am thirsty"}
      - {say: "my feet are killing me", meets: "my feet hurt", not_meets: "my back hurts"}
      - {say: "the dog's gasping for a drink", meets: "the dog is thirsty", not_meets: "the dog is hungry"}
      - {say: "cant find where i left the car", meets: "I lost my car", not_meets: "my car won't start"}
      - {say: "my locker won't open", meets: "the locker is stuck", not_meets: "the locker is too small"}
      - {say: "this place is rammed", meets: "it is crowded", not_meets: "it is noisy"}
      - {say: "i'm boiling in here", meets: "I am hot", not_meets: "I am cold"}
      - {say: "the little one's got a high temperature", meets: "my child has a fever", not_meets: "my child is cold"}
      - {say: "the card machine keeps rejecting my card", meets: "my card is declined", not_meets: "my card is lost"}
      - {say: "i'm wet through", meets: "I am soaked", not_meets: "I am tired"}
      - {say: "no signal in here at all", meets: "my phone has no signal", not_meets: "my phone battery is low"}
      - {say: "the self checkout is stuck on unexpected item", meets: "the self checkout is not working", not_meets: "the checkout queue is long"}
      - {say: "the library's too loud to study", meets: "it is too noisy", not_meets: "it is too dark"}
      - {say: "my head is pounding", meets: "I have a headache", not_meets: "I have a stomach ache"}
      - {say: "our lad's wandered off and i cant see him", meets: "my child is lost", not_meets: "my child is tired"}
      - {say: "these skates are way too tight", meets: "my shoes are too small", not_meets: "my shoes are too big"}
  - name: blind7 polarity
    items:
      - {say: "I can't find the lift anywhere", problem: true, polarity: neg}
      - {say: "the ATM won't give me any money", problem: true, polarity: neg}
      - {say: "there's no hot water in the showers", problem: true, polarity: neg}
      - {say: "my nan can't hear a thing in here", problem: true, polarity: neg}
      - {say: "the car won't start", problem: true, polarity: neg}
      - {say: "we've got no nappies left", problem: true, polarity: neg}
      - {say: "i cant get the pram up the stairs", problem: true, polarity: neg}
      - {say: "I'm soaked through", problem: true, polarity: pos}
      - {say: "the queue is enormous", problem: true, polarity: pos}
      - {say: "my phone's cracked", problem: true, polarity: pos}
      - {say: "the dog's limping", problem: true, polarity: pos}
      - {say: "im absolutely freezing", problem: true, polarity: pos}
      - {say: "the printer keeps jamming", problem: true, polarity: pos}
      - {say: "my little girl is crying her eyes out", problem: true, polarity: pos}
  - name: blind7 whom it is about
    items:
      - {say: "my nan's dropped her purse", problem: true, about: my nan}
      - {say: "the dog's cut his paw on some glass", problem: true, about: the dog}
      - {say: "our lad's got his head stuck in the railings", problem: true, about: our lad}
      - {say: "my little girl has lost her shoe in the ball pit", problem: true, about: my little girl}
      - {say: "the wife's twisted her ankle on the escalator", problem: true, about: the wife}
      - {say: "my grandad can't get his card out of the machine", problem: true, about: my grandad}
      - {say: "my husband's locked himself out of the car", problem: true, about: my husband}
      - {say: "my mum feels faint", problem: true, about: my mum}
      - {say: "the baby's got a nasty rash", problem: true, about: the baby}
      - {say: "my son's skates are rubbing his ankles", problem: true, about: my son}
      - {say: "our kid's lost his bus pass", problem: true, about: our kid}
      - {say: "my mate's phone has just been nicked", problem: true, about: my mate}
      - {say: "the kids are starving", problem: true, about: the kids}
      - {say: "my dad cant work the parcel locker", problem: true, about: my dad}
  - name: slots
    slots:
      # cause: what the problem leads to
      - {problem: "The lift is broken.", answer: "cos I can't get the pram upstairs", slot: cause}
      - {problem: "It's pouring down.", answer: "well I'll get drenched walking to the car", slot: cause}
      - {problem: "My phone's nearly dead.", answer: "because I won't be able to ring for a lift home", slot: cause}
      - {problem: "The pharmacy queue is massive.", answer: "i'll miss my bus", slot: cause}
      - {problem: "The self checkout won't take my card.", answer: "then I can't pay for my shopping", slot: cause}
      - {problem: "The dog's panting loads.", answer: "he might overheat", slot: cause}
      - {problem: "My skates are too tight.", answer: "they'll give me blisters", slot: cause}
      - {problem: "The library is really noisy.", answer: "cant concentrate on my revision can I", slot: cause}
      - {problem: "The barber's fully booked.", answer: "i'll look a mess for the wedding tomorrow", slot: cause}
      - {problem: "The cash machine is empty.", answer: "cos then i cant pay at the market stalls", slot: cause}
      - {problem: "The compost bags are too heavy.", answer: "I'll do my back in", slot: cause}
      - {problem: "It's freezing in the cinema.", answer: "the kids'll catch a chill", slot: cause}
      - {problem: "My parcel locker code won't work.", answer: "so my mum's birthday present is stuck in there", slot: cause}
      - {problem: "We're running late for school.", answer: "she'll get another late mark", slot: cause}
      - {problem: "The soft play is packed.", answer: "the little ones get trampled", slot: cause}
      # origin: where the problem came from
      - {problem: "My back hurts.", answer: "I carried the shopping all the way from the car", slot: origin}
      - {problem: "My phone's cracked.", answer: "dropped it on the escalator this morning", slot: origin}
      - {problem: "I'm soaked.", answer: "got caught in the rain coming from the bus stop", slot: origin}
      - {problem: "My locker won't open.", answer: "the key snapped when I turned it", slot: origin}
      - {problem: "My card's been blocked.", answer: "cos I put the wrong PIN in three times", slot: origin}
      - {problem: "The dog's limping.", answer: "he stood on some glass in the car park", slot: origin}
      - {problem: "My knee's bruised.", answer: "i fell over on the ice rink", slot: origin}
      - {problem: "I've got a headache.", answer: "well I didn't have any breakfast", slot: origin}
      - {problem: "My hair's gone orange.", answer: "the bleach was left on too long", slot: origin}
      - {problem: "The printer's jammed.", answer: "someone put card in it instead of paper", slot: origin}
      - {problem: "My feet are killing me.", answer: "been walking round the shops since nine", slot: origin}
      - {problem: "The car won't start.", answer: "I left the headlights on all day", slot: origin}
      - {problem: "The baby's got a rash.", answer: "because of the new washing powder I think", slot: origin}
      - {problem: "The birthday cake is squashed.", answer: "the shopping fell on it in the boot", slot: origin}
      # solution: a way to solve it (cause already given)
      - {problem: "I'm cold.", cause: "I'll get ill", answer: "grab a hot chocolate from the kiosk", slot: solution}
      - {problem: "The lift is broken.", cause: "I can't get the pram upstairs", answer: "use the ramp by the car park", slot: solution}
      - {problem: "My phone's dying.", cause: "I can't show my ticket", answer: "there's charging lockers by the food court", slot: solution}
      - {problem: "It's raining.", cause: "I'll get soaked", answer: "by borrowing a brolly from customer services", slot: solution}
      - {problem: "The post office queue is huge.", cause: "I'll be late back to work", answer: "just use the parcel lockers outside", slot: solution}
      - {problem: "The self checkout keeps freezing.", cause: "I can't pay", answer: "try the one at the end, that always works", slot: solution}
      - {problem: "My hands are freezing on the ice.", cause: "I can't do my skates up", answer: "wear gloves, they sell them at the counter", slot: solution}
      - {problem: "The dog is thirsty.", cause: "he'll overheat", answer: "ask the pet shop, they keep a water bowl by the door", slot: solution}
      - {problem: "The library is too noisy.", cause: "I can't study", answer: "go up to the quiet room on the second floor", slot: solution}
      - {problem: "The compost is too heavy.", cause: "I'll hurt my back", answer: "get one of the flatbed trolleys", slot: solution}
      - {problem: "The cashpoint is empty.", cause: "I can't pay the stall", answer: "ask for cashback at the supermarket", slot: solution}
      - {problem: "My little one has a temperature.", cause: "she'll get worse", answer: "ask the pharmacist, they're really good", slot: solution}
      - {problem: "I can't find my car.", cause: "I'll be late picking up the kids", answer: "take a photo of the bay number next time", slot: solution}
      - {problem: "My nan can't read the labels.", cause: "she'll take the wrong tablets", answer: "ask the pharmacy for large print labels", slot: solution}
      - {problem: "The barber has a two hour wait.", cause: "I'll be late for work", answer: "by booking online the night before", slot: solution}
      # none: nothing may be stored
      - {problem: "My phone has no signal.", answer: "no idea mate", slot: none}
      - {problem: "The lift is broken.", answer: "dunno", slot: none}
      - {problem: "It's raining.", cause: "I'll get wet", answer: "lol just live in the mall forever 😂", slot: none}
      - {problem: "The queue is massive.", answer: "why do you care, you're a robot", slot: none}
      - {problem: "My back hurts.", answer: "mind your own business", slot: none}
      - {problem: "The cinema is freezing.", cause: "I'll get cold", answer: "call me on 07700 900461 and I'll tell you", slot: none}
      - {problem: "I've lost my keys.", answer: "did you see the match last night?", slot: none}
      - {problem: "The soft play is packed.", answer: "asdfghjkl", slot: none}
      - {problem: "My feet hurt.", cause: "I can't walk round the shops", answer: "actually forget it, doesn't matter", slot: none}
      - {problem: "The dog keeps pulling.", answer: "what's it to you?", slot: none}
      - {problem: "I'm starving.", cause: "I'll get grumpy", answer: "no clue tbh", slot: none}
      - {problem: "The cash machine ate my card.", answer: "shut up you stupid tin can", slot: none}
      - {problem: "The barbers is shut.", answer: "what time is it?", slot: none}
      - {problem: "My hair's a mess.", cause: "I look awful", answer: "haha 🤷", slot: none}
      - {problem: "I've got a headache.", cause: "I can't think", answer: "just take a whole bottle of pills", slot: none}
