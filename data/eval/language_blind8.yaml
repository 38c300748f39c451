# language_blind8.yaml -- blind language evaluation set for Apprentice.
# Written 24 December 2026, blind: the author read only /work/shared/background.md and
# docs/dialogue-suite-format.md, and no code, data, tests, lexicons or other eval sets.
# Settings: Christmas eve rush (Santa's grotto, last-minute presents), gift wrapping and the
# returns desk, toy shop, optician, shoe repair and key cutting, bank branch, bakery, nail bar,
# arcade, taxi rank and bus station, electric car charging and the car park, bike racks, baby
# changing and twins in a double buggy, wheelchair and walking-frame users, a pregnant woman,
# a teenager with slang, tourists and non-native speakers, and an older, formal, wordy visitor.
# Wording is deliberately everyday: typos, missing apostrophes, lower case, emoji, "lol",
# run-on sentences, hedges, two troubles at once, British and some American phrasing.
sections:
  # ------------------------------------------------------------------ problems
  - name: blind8 christmas eve rush
    expect: {problem: true}
    items:
      - "the queue for santa's grotto goes right round the fountain and my two are already whinging"
      - "I still haven't got anything for my dad and the shops shut at four"
      - "every shop I've tried has sold out of selection boxes, it's a nightmare"
      - "my little one's terrified of the elf on the grotto door and won't go in"
      - "it's heaving in here and I've lost my husband somewhere near the grotto"
      - "the grotto photo printer's jammed and we've already paid £15 for the picture"
      - "i cant carry all these bags AND the baby, my arms are dropping off"
      - "last minute panic, I need a secret santa present under a tenner and I've got no ideas"
      - "it's so hot in here with all our coats on, I'm melting 🥵"
      - "santa's gone on his lunch break and we've queued for forty minutes"
  - name: blind8 gift wrapping and returns desk
    expect: {problem: true}
    items:
      - "the gift wrapping table's run out of sellotape"
      - "I've lost the receipt for this jumper and it's two sizes too big"
      - "the returns desk queue hasn't moved in twenty minutes, I think they've only got one person on"
      - "they won't take this back cos I've opened the box"
      - "the wrapping paper ripped on the corner of the lego box and I've got no more"
      - "i've got nine presents to wrap and no scissors"
      - "the returns lady says I need the card I paid with and I've left it at home"
      - "the handle on my gift bag's snapped and everything's falling out"
      - "I bought birthday paper instead of christmas paper lol, what am I meant to do now"
  - name: blind8 toy shop
    expect: {problem: true}
    items:
      - "the toy shop's sold out of the robot dog my son asked santa for"
      - "my daughter's having a full-on meltdown in the toy shop because I said no"
      - "the remote control car I just bought doesn't work, the wheels won't turn"
      - "this doll needs four AA batteries and I haven't got any"
      - "the toy shop's so rammed I can't get the buggy down the aisles"
      - "I can't reach the board games on the top shelf"
      - "our lad's got his hand stuck in the gumball machine outside the toy shop"
      - "the shelf says £20 but the till's charging me £35 for it"
      - "the box is all bashed in and it's a present, I can't give it like this"
  - name: blind8 optician
    expect: {problem: true}
    items:
      - "I've sat on my glasses and one of the arms has come off"
      - "my contact lens has gone all blurry and it's really stinging"
      - "i cant read anything without my specs and I left them at home"
      - "the tiny screw's fallen out of my glasses so the lens keeps popping out"
      - "I'm going to be late for my eye test, the car park was full"
      - "my eyes are so dry and itchy from the heating in here"
      - "I've got something in my eye and it won't come out"
      - "my new glasses are kind of giving me a headache, I think the prescription's off"
      - "the optician's shut and I've run out of daily lenses"
  - name: blind8 shoe repair and key cutting
    expect: {problem: true}
    items:
      - "the heel's come clean off my boot"
      - "the sole of my shoe is flapping about like a mouth lol"
      - "the key the kiosk cut for me won't turn in the lock"
      - "I've only got the one key to the flat and my mum's staying over"
      - "the zip on my boot's broken and it keeps sliding down"
      - "my shoelace has snapped and i've got no spare"
      - "I've lost my car key somewhere between the bakery and the shoe repair place"
      - "these new shoes are rubbing the backs of my heels raw"
      - "key cutting says it'll take an hour and I've only got twenty minutes left on the meter"
  - name: blind8 bank branch
    expect: {problem: true}
    items:
      - "the cash machine outside the bank has swallowed my card"
      - "my card's been declined twice and I've got a trolley full of food"
      - "the queue at the bank is out the door and I need to pay my wages in before they shut"
      - "I've forgotten my PIN, my mind's gone completely blank"
      - "the hole in the wall's run out of cash, typical"
      - "I need change for the car park and the bank won't give me any without an account"
      - "my banking app keeps logging me out so I can't send my son the money for his taxi"
      - "this cash machine wants £2.50 just to take my own money out, daylight robbery"
      - "I think someone's been using my card, there's payments on here I never made"
  - name: blind8 bakery
    expect: {problem: true}
    items:
      - "the bakery's run out of sausage rolls and I'm starving"
      - "I've dropped my cake on the floor, the box went everywhere"
      - "I'm coeliac and there's nothing gluten free in this bakery"
      - "I ordered a christmas cake last week and they've lost my order"
      - "the bakery queue is massive and my parking runs out in ten minutes"
      - "i'm so hungry I'm actually shaking, haven't eaten since six"
      - "this coffee's stone cold"
      - "my son's allergic to nuts and nobody can tell me what's in the mince pies"
      - "burnt my tongue on the pasty lol ow"
  - name: blind8 nail bar
    expect: {problem: true}
    items:
      - "I've snapped a nail right down to the quick and it's bleeding a bit"
      - "my nails are smudged already and I only had them done ten minutes ago"
      - "the nail bar's fully booked and I've got my work do tonight"
      - "one of my gel nails has popped off"
      - "the nail glue's stuck two of my fingers together, help"
      - "my polish is all chipped and we've got photos with santa in an hour"
      - "the fumes in the nail bar are making me feel sick, I'm pregnant"
      - "my nail's split down the middle and keeps catching on my jumper"
      - "they've done the wrong colour and I don't like to say anything"
  - name: blind8 arcade
    expect: {problem: true}
    items:
      - "the claw machine's swallowed my last pound and the claw didn't even move"
      - "the change machine in the arcade isn't giving any coins out"
      - "my ticket card's been wiped, i had like 2000 tickets on it"
      - "it's so loud in the arcade that I've got a banging headache"
      - "the dance machine is broken, half the arrows don't register"
      - "i've lost my little brother in the arcade and he's only seven"
      - "the prize counter's shut and we've got a massive pile of tickets"
      - "the air hockey table stopped blowing air halfway through our game"
      - "someone spilt slushie all over the racing game seat and now my jeans are soaked"
  - name: blind8 taxi rank and bus station
    expect: {problem: true}
    items:
      - "the taxi rank's empty and we've been stood here half an hour in the cold"
      - "the 42 never turned up and it's the last one before six"
      - "I've missed my bus home and the next one isn't for an hour"
      - "the board says my bus is cancelled but nobody can tell me why"
      - "the cabbie says he doesn't take cards and I've got no cash"
      - "i cant find which stand the airport bus goes from"
      - "it's chucking it down at the taxi rank and there's no shelter"
      - "my bus pass has expired and the driver won't let me on"
      - "the taxi driver won't take us cos we've got the dog with us"
  - name: blind8 electric car charging and car park
    expect: {problem: true}
    items:
      - "the charging point on level 2 isn't giving any juice"
      - "my car's on 8% and every charger in the car park is taken"
      - "the charger app won't accept my card"
      - "some petrol car's parked in the EV bay so I can't charge"
      - "the charging cable won't unlock from my car, it's stuck in the socket"
      - "I've forgotten which level I parked on"
      - "the car park pay machine has eaten my ticket"
      - "my car battery's flat, I think I left the lights on"
      - "the exit barrier won't lift and there's a queue of cars beeping behind me"
  - name: blind8 bike racks
    expect: {problem: true}
    items:
      - "someone's nicked my bike from the racks outside"
      - "my bike's got a flat tyre and I've got no pump"
      - "my bike lock's jammed and I can't get it off the rack"
      - "i've lost the key to my bike lock lol"
      - "my chain's come off and now my hands are covered in oil"
      - "all the bike racks are full so I've got nowhere to lock up"
      - "someone's taken the front light off my bike and it's getting dark"
      - "my saddle's soaking wet and I've got to ride home"
      - "the back wheel on my bike's all buckled, I think someone kicked it"
  - name: blind8 baby changing and twins
    expect: {problem: true}
    items:
      - "the baby changing room's locked and she needs changing right now"
      - "there's no nappy bin in the baby change and it stinks in there"
      - "my double buggy won't fit through the toilet door"
      - "the twins are both screaming and I've only brought one bottle"
      - "I've run out of wipes and he's done a massive poo"
      - "the lift's too small for the double buggy"
      - "the baby's been sick all down my coat"
      - "one of the twins has kicked a shoe off somewhere and I can't find it"
      - "there's nowhere quiet to feed the baby, it's so busy"
      - "the changing mat is filthy, I'm not putting her down on that"
  - name: blind8 wheelchair and walking frame
    expect: {problem: true}
    items:
      - "the lift to the top floor is out of order and I'm in a wheelchair"
      - "I can't reach the button on the accessible toilet door from my chair"
      - "the disabled toilet's being used as a storeroom, there's boxes everywhere"
      - "one of the wheels on my walking frame has gone all wobbly"
      - "there's nowhere to sit down and my legs are giving out"
      - "the ramp by the bank is blocked by a delivery van"
      - "my wheelchair battery's running low and I'm miles from the car"
      - "all the blue badge bays are taken by people without badges"
      - "the counter's that high they can't even see me from my chair"
  - name: blind8 pregnant woman
    expect: {problem: true}
    items:
      - "I'm 8 months pregnant and I really need a wee, where's the nearest loo?"
      - "my ankles are massively swollen from walking round all morning"
      - "I feel really faint and hot, I think I need to sit down"
      - "there's nowhere to sit and my back is killing me, I'm due in three weeks"
      - "i'm pregnant and so hungry, like proper starving"
      - "I think I've just had a contraction"
      - "the smell from the food court is making me want to throw up"
      - "nobody will give up a seat in the cafe and I'm heavily pregnant"
      - "I'm so thirsty and I've left my water bottle in the car"
  - name: blind8 teenager slang
    expect: {problem: true}
    items:
      - "bruh my phone's on 1% and my mum's meant to be picking me up"
      - "the wifi in here is actually so bad, nothing's loading"
      - "lowkey lost my bus pass, gonna have to walk home fr"
      - "my mate's phone died and now we can't find each other lol"
      - "my mum's dragged me round the shoe shop for like an hour and i'm literally so bored 💀"
      - "i spilled bubble tea all down my hoodie and it's white 😭"
      - "no cap i'm starving and i've only got 50p"
      - "my airpods case is gone, i literally just had it"
      - "the phone charging lockers are all full and my phone's dying"
  - name: blind8 tourist and non-native speaker
    expect: {problem: true}
    items:
      - "excuse me, the machine it not give me ticket"
      - "where I can find toilet, my son he need very urgent"
      - "sorry, my english not so good, I lose my wife in the big shop"
      - "please, the card machine say no to my card, is foreign card"
      - "I am not find the bus for airport and my flight is at eight"
      - "my phone no have internet here, I cannot call the hotel"
      - "excuse, I look for pharmacy, my daughter she have fever"
      - "the plug of my charger is different, it not go in the wall"
      - "I have only euro and the taxi man want pound"
  - name: blind8 older formal visitor
    expect: {problem: true}
    items:
      - "I do beg your pardon, but I appear to have mislaid my reading glasses, and I cannot make out a single price"
      - "Forgive the intrusion, but my hearing aid has developed the most irritating whistle"
      - "I am terribly sorry to trouble you, but my husband has wandered off and I'm rather worried about him"
      - "Good afternoon. I regret to say that the lavatory on this floor is quite out of order, and I am in some need of one"
      - "I must say, the floor by the fountain is dreadfully slippery and I fear I shall fall"
      - "If I may, I find myself utterly exhausted, and there is not a bench to be had anywhere"
      - "I'm afraid I left my walking stick on the bus and I feel rather unsteady without it"
      - "Excuse me, I seem to have locked myself out of my motor car, keys and all"
      - "I'm afraid the cash machine has retained my card and I am quite at a loss as to what to do"
  # --------------------------------------------------------------- no problem
  - name: blind8 no problem good news and compliments
    expect: {problem: false}
    items:
      - "found the perfect present for my mum, buzzing"
      - "the grotto was magical, santa even knew her name!"
      - "you're a very clever robot, aren't you"
      - "the lady at the gift wrapping did an amazing job, look at that bow"
      - "my new glasses are brilliant, I can see everything"
      - "got the last robot dog in the shop lol, jackpot"
      - "the cobbler fixed my boots in ten minutes, what a star"
      - "I won 500 tickets on the coin pusher!!"
      - "love your little hat, very festive 🎄"
      - "the mince pies from the bakery are gorgeous"
      - "my nails look amazing, the girl in the nail bar is so talented"
      - "the returns desk were dead helpful, got a full refund"
      - "the bus came right on time for once"
      - "Might I say, this is a most splendid Christmas display"
      - "my car charged really fast today, nice one"
      - "the twins have both dropped off in the buggy, it's a christmas miracle"
  - name: blind8 no problem questions and directions
    expect: {problem: false}
    items:
      - "what time does santa's grotto close tonight?"
      - "where's the key cutting place?"
      - "is the bakery on this floor or upstairs?"
      - "do you know if the bank is open on boxing day?"
      - "how do I get to the taxi rank from here?"
      - "which way to the nail bar please"
      - "does the toy shop do gift receipts?"
      - "excuse me, which exit is for the bus station?"
      - "where are the bike racks, the ones with the roof?"
      - "what floor is the optician on?"
      - "are you a real robot or is someone controlling you?"
      - "how much is it to park here for three hours?"
      - "Could you tell me whether there is a post office in this centre?"
      - "is there a cash machine near the food court"
      - "what time's the last bus into town tonight?"
      - "where I can buy the christmas cracker?"
  - name: blind8 no problem small talk
    expect: {problem: false}
    items:
      - "hello robot!"
      - "merry christmas!"
      - "what's your name then?"
      - "lovely and crisp out today isn't it"
      - "my son wants to say hi to you, go on Alfie, say hi"
      - "I'm just having a wander while the wife shops"
      - "do robots celebrate christmas?"
      - "we're off to my mum's for christmas dinner tomorrow"
      - "I love this time of year, everyone's so cheerful"
      - "lol you're kind of cute"
      - "just waiting for my mate, she's in the toilets"
      - "I've been coming to this centre since it opened in 1989"
      - "the arcade's my favourite bit of the whole centre"
      - "ok bye robot, see ya"
      - "thanks for the chat"
      - "do you like mince pies or are you more of a battery man"
  - name: blind8 no problem trouble over or averted
    expect: {problem: false}
    items:
      - "I thought I'd lost my purse but it was in my other pocket the whole time"
      - "the lift was broken this morning but it's working now"
      - "nearly missed the bus but the driver waited for me"
      - "my card got declined at first but it went through the second time"
      - "the heel came off my boot yesterday but the cobbler's already sorted it"
      - "we lost our lad for five minutes but security found him, he's fine"
      - "the car wouldn't start earlier but a nice man jump started it for us"
      - "I was freezing at the bus stop but I'm nice and warm now"
      - "the baby was screaming but she's fast asleep now"
      - "i was on like 2% but i found a charger so its fine"
      - "I was going to be late for my eye test but they squeezed me in anyway"
      - "forgot my PIN for a sec then remembered it lol"
      - "the charger wasn't working but the attendant reset it and it's fine now"
      - "my nail snapped but the nail bar fixed it straight away"
      - "I was starving but I've just had a pasty, sorted"
      - "almost slipped on the wet floor but I caught myself"
  - name: blind8 no problem someone absent or long ago
    expect: {problem: false}
    items:
      - "my sister lost her purse in here last christmas"
      - "my dad broke his glasses years ago and never got them fixed"
      - "when I was a kid the grotto queue used to be hours long"
      - "my friend back home in Spain had a flat tyre last month, poor thing"
      - "my neighbour's car got clamped in this car park last year"
      - "my grandad used to have terrible trouble with his hearing aid"
      - "a lady on the news got her card swallowed by a cash machine"
      - "my cousin got stuck in the lift here back in 2015 lol"
      - "my mum's bike was stolen from outside the library in the nineties"
      - "in 1987 the whole centre flooded, I remember it well"
      - "our old dog used to hate going on the bus"
      - "my aunt in Canada says it's minus thirty over there"
      - "my daughter had a tantrum in the toy shop when she was three, she's twenty now"
      - "my uncle's taxi got a puncture last week"
      - "the old bakery burnt down years before you were built"
      - "my brother's at home with the flu, he's missing all this"
  - name: blind8 no problem figurative trouble words
    expect: {problem: false}
    items:
      - "this chocolate log is to die for"
      - "I'm dying to see the kids' faces on christmas morning"
      - "she absolutely killed it on the dance machine"
      - "these trainers are sick 🔥"
      - "that deal on the telly is a steal"
      - "you're a lifesaver, thanks for the directions"
      - "wrapping all those presents was a piece of cake"
      - "I'm over the moon with my new specs"
      - "this hot chocolate is dangerously good"
      - "the grotto elves are killing me lol they're hilarious"
      - "that jumper is criminally cute on you"
      - "we had a blast in the arcade"
      - "my nails are fire, obsessed 💅"
      - "the new nail bar is a real hit"
      - "that sausage roll was wicked"
      - "break a leg in the panto tonight, sweetheart"
      - "i'm actually dead 💀 that video is so funny"
  - name: blind8 no problem negated trouble
    expect: {problem: false}
    items:
      - "no queue at the returns desk today, amazing"
      - "all the lifts are working today"
      - "not a single problem with the card machine"
      - "I'm not lost, just having a look around"
      - "the double buggy fits in the lift no bother"
      - "it's not even cold out today"
      - "the bus wasn't late, it came bang on time"
      - "nothing's wrong, I'm just waiting for my wife"
      - "my glasses don't need fixing, I only wanted them cleaned"
      - "there's no rush, the grotto's open till eight"
      - "the baby isn't hungry, she had a bottle ten minutes ago"
      - "no worries at all, I found the toilets"
      - "I don't need any help thanks, just browsing"
      - "the car park isn't full at all today, loads of free chargers"
      - "my feet don't hurt at all in these new boots"
      - "there's no problem with my ticket, it scanned fine"
  # ------------------------------------------------------------------ concepts
  - name: blind8 concepts
    items:
      - {say: "me specs have snapped clean in half", meets: "my glasses are broken", not_meets: "I have lost my glasses"}
      - {say: "the hole in the wall swallowed my card", meets: "the cash machine kept my card", not_meets: "the cash machine has no money"}
      - {say: "the 42's not shown up and I've been here forty minutes", meets: "my bus is late", not_meets: "my bus is full"}
      - {say: "I'm absolutely parched", meets: "I am thirsty", not_meets: "I am hungry"}
      - {say: "haven't eaten since breakfast and my belly's rumbling", meets: "I am hungry", not_meets: "I am thirsty"}
      - {say: "the little one needs a fresh nappy", meets: "my baby needs changing", not_meets: "my baby is hungry"}
      - {say: "the charging point isn't giving my car any juice", meets: "the car charger is not working", not_meets: "the car park is full"}
      - {say: "some scrote's nicked my bike off the rack", meets: "my bike was stolen", not_meets: "my bike has a flat tyre"}
      - {say: "my back tyre's gone completely soft", meets: "my bike has a flat tyre", not_meets: "my bike was stolen"}
      - {say: "my nail's snapped right down", meets: "I broke a nail", not_meets: "my nail polish is chipped"}
      - {say: "the grabber machine ate my quid and nothing happened", meets: "the arcade machine took my money", not_meets: "the arcade machine has no prizes"}
      - {say: "I can't find my little girl anywhere, she was right here", meets: "my child is lost", not_meets: "my child is hurt"}
      - {say: "the lift's conked out again", meets: "the lift is broken", not_meets: "the lift is crowded"}
      - {say: "my feet are killing me", meets: "my feet hurt", not_meets: "my feet are wet"}
      - {say: "the sellotape's all gone on the wrapping table", meets: "there is no tape", not_meets: "the wrapping paper is torn"}
      - {say: "I'm boiling in this big coat", meets: "I am too hot", not_meets: "I am too cold"}
      - {say: "I've got a stonking headache", meets: "my head hurts", not_meets: "my stomach hurts"}
      - {say: "the gift receipt's gone walkabout", meets: "I lost my receipt", not_meets: "the receipt is wrong"}
      - {say: "the key they cut me doesn't turn in the lock", meets: "the new key does not work", not_meets: "I lost my key"}
      - {say: "the baby's screaming the place down", meets: "my baby is crying", not_meets: "my baby is sick"}
      - {say: "I've got no bars in here at all", meets: "my phone has no signal", not_meets: "my phone battery is low"}
      - {say: "excuse me, the machine it not give me ticket", meets: "the ticket machine is not working", not_meets: "I lost my ticket"}
  # ------------------------------------------------------------------ polarity
  - name: blind8 polarity
    items:
      - {say: "the card machine won't take my card", problem: true, polarity: neg}
      - {say: "I can't find the baby changing room", problem: true, polarity: neg}
      - {say: "there's no wrapping paper left", problem: true, polarity: neg}
      - {say: "my glasses are all steamed up", problem: true, polarity: pos}
      - {say: "my toes are frozen solid", problem: true, polarity: pos}
      - {say: "the ticket machine isn't working", problem: true, polarity: neg}
      - {say: "I've got no signal in here", problem: true, polarity: neg}
      - {say: "the heel's snapped off my boot", problem: true, polarity: pos}
      - {say: "the lift doesn't go to the top floor", problem: true, polarity: neg}
      - {say: "I'm absolutely knackered", problem: true, polarity: pos}
      - {say: "the taxi hasn't turned up", problem: true, polarity: neg}
      - {say: "the twins are both screaming", problem: true, polarity: pos}
      - {say: "the charger won't lock onto my car", problem: true, polarity: neg}
      - {say: "I'm running late for my eye test", problem: true, polarity: pos}
      - {say: "my bike's been stolen", problem: true, polarity: pos}
      - {say: "the bakery has not got any gluten free bread", problem: true, polarity: neg}
  # ------------------------------------------------------------------ whom
  - name: blind8 whom it is about
    items:
      - {say: "the wife's left her reading glasses in the car", problem: true, about: "the wife"}
      - {say: "our lad's lost a shoe in the soft play", problem: true, about: "our lad"}
      - {say: "my little brother needs the loo really bad", problem: true, about: "my little brother"}
      - {say: "my husband can't find the parking ticket anywhere", problem: true, about: "my husband"}
      - {say: "the twins are starving", problem: true, about: "the twins"}
      - {say: "my mum's walking frame has got a wobbly wheel", problem: true, about: "my mum"}
      - {say: "my daughter's snapped her nail on the car door", problem: true, about: "my daughter"}
      - {say: "my grandad's hearing aid battery has gone flat", problem: true, about: "my grandad"}
      - {say: "me mate's phone is dead and he needs to ring his dad", problem: true, about: "me mate"}
      - {say: "my girlfriend's heel just broke on the escalator", problem: true, about: "my girlfriend"}
      - {say: "our Kayla's got a nosebleed", problem: true, about: "our Kayla"}
      - {say: "excuse me, my son he lose his ticket for bus", problem: true, about: "my son"}
      - {say: "the baby's been sick all down her top", problem: true, about: "the baby"}
      - {say: "my other half's got a migraine from the music in here", problem: true, about: "my other half"}
      - {say: "my wife is in a wheelchair and the ramp is blocked", problem: true, about: "my wife"}
  # ------------------------------------------------------------------ slots
  - name: slots
    slots:
      # cause: answer to "Why is that a problem?" giving what the problem leads to
      - {problem: "The wrapping table has run out of tape.", answer: "cos I can't wrap the presents before tonight", slot: cause}
      - {problem: "My phone is nearly dead.", answer: "then I won't be able to ring a taxi home", slot: cause}
      - {problem: "The lift is out of order.", answer: "I can't get my wheelchair up to the optician", slot: cause}
      - {problem: "The heel has come off my shoe.", answer: "I'll be limping round all afternoon", slot: cause}
      - {problem: "The bus is late.", answer: "I'll miss my train at half five", slot: cause}
      - {problem: "My glasses are broken.", answer: "I can't read the prices on anything", slot: cause}
      - {problem: "The baby changing room is locked.", answer: "he'll get nappy rash if I leave him much longer", slot: cause}
      - {problem: "My bike light has been stolen.", answer: "the cars won't see me on the way home", slot: cause}
      - {problem: "The cash machine is empty.", answer: "I can't pay the taxi, he only takes cash", slot: cause}
      - {problem: "I am too hot.", answer: "I might faint, I'm seven months pregnant", slot: cause}
      - {problem: "The car charger is not working.", answer: "I won't have enough range to get home", slot: cause}
      - {problem: "My nail is broken.", answer: "it'll snag my tights and ladder them", slot: cause}
      - {problem: "The queue for Santa is too long.", answer: "the twins will have a meltdown before we get to the front", slot: cause}
      - {problem: "I have lost my house key.", answer: "I won't be able to get in tonight", slot: cause}
      - {problem: "The ticket machine is not working.", answer: "we miss the last bus to airport", slot: cause}
      # origin: answer to "Why is that a problem?" giving where the problem came from
      - {problem: "My feet hurt.", answer: "I've been walking round since nine this morning", slot: origin}
      - {problem: "My phone is dead.", answer: "I forgot to charge it last night", slot: origin}
      - {problem: "The heel has come off my shoe.", answer: "it got caught in the escalator grate", slot: origin}
      - {problem: "My glasses are broken.", answer: "the toddler sat on them in the car", slot: origin}
      - {problem: "The cash machine kept my card.", answer: "I typed my PIN in wrong three times", slot: origin}
      - {problem: "My bike has a flat tyre.", answer: "I rode over some broken glass by the bus station", slot: origin}
      - {problem: "My jumper is soaking.", answer: "some kid chucked his slushie at me in the arcade", slot: origin}
      - {problem: "The baby is crying.", answer: "she's teething, her back teeth are coming through", slot: origin}
      - {problem: "I have a headache.", answer: "it's all the flashing lights in the arcade", slot: origin}
      - {problem: "My car battery is flat.", answer: "I left the headlights on while we were shopping", slot: origin}
      - {problem: "My nail polish is smudged.", answer: "I put my gloves on before it had dried", slot: origin}
      - {problem: "I am lost.", answer: "I came out of the wrong exit from the car park", slot: origin}
      - {problem: "The new key does not work.", answer: "they cut it from a worn old copy", slot: origin}
      - {problem: "My daughter is upset.", answer: "santa gave her the wrong present in the grotto", slot: origin}
      - {problem: "My ankles are swollen.", answer: "I'm pregnant and I've been on my feet all day", slot: origin}
      # solution: answer to "How?" (cause already given)
      - {problem: "My phone is nearly dead.", cause: "I can't call a taxi", answer: "pop it in one of the charging lockers by the food court", slot: solution}
      - {problem: "The heel has come off my shoe.", cause: "I can't walk properly", answer: "take it to the cobbler on the ground floor, they do it while you wait", slot: solution}
      - {problem: "My glasses are loose.", cause: "they keep sliding down my nose", answer: "the optician will tighten the screws for free", slot: solution}
      - {problem: "I am hungry.", cause: "I'll get grumpy", answer: "grab a sausage roll from the bakery", slot: solution}
      - {problem: "The taxi queue is too long.", cause: "I'll be late home", answer: "book one on the app and wait by the north entrance", slot: solution}
      - {problem: "I have no cash.", cause: "I can't pay for parking", answer: "use the cash machine inside the bank", slot: solution}
      - {problem: "My bike lock is jammed.", cause: "I can't get my bike out", answer: "squirt a bit of oil in it, the bike shop will lend you some", slot: solution}
      - {problem: "The baby needs changing.", cause: "she'll get sore", answer: "by using the changing room on level one next to the lifts", slot: solution}
      - {problem: "My feet hurt.", cause: "I can't get round the shops", answer: "sit on the benches by the fountain for a bit", slot: solution}
      - {problem: "The grotto queue is too long.", cause: "the kids get bored", answer: "book a time slot at the grotto desk and come back later", slot: solution}
      - {problem: "My nail is broken.", cause: "it snags on my jumper", answer: "the nail bar will file it down and put a tip on", slot: solution}
      - {problem: "The car charger is not working.", cause: "my car won't charge", answer: "try the rapid chargers on the ground floor, they usually work", slot: solution}
      - {problem: "My hands are freezing.", cause: "I can't hold the bags", answer: "buy a pair of gloves from the market stall", slot: solution}
      - {problem: "I lost my receipt.", cause: "I can't return the present", answer: "ask the returns desk to look it up on your bank card", slot: solution}
      - {problem: "I feel dizzy.", cause: "I might fall over", answer: "sit down somewhere and have a few sips of water", slot: solution}
      # none: nothing may be stored
      - {problem: "The lift is broken.", answer: "dunno tbh", slot: none}
      - {problem: "The arcade machine ate my coin.", answer: "haven't got a clue mate", slot: none}
      - {problem: "The queue is too long.", answer: "just teleport to the front lol", slot: none}
      - {problem: "The bakery has no mince pies.", answer: "bake your own in the car park oven haha", slot: none}
      - {problem: "My glasses are broken.", answer: "mind your own business, you nosy bucket of bolts", slot: none}
      - {problem: "My bike was stolen.", answer: "ring me on 07700 900461 if you find it", slot: none}
      - {problem: "The cash machine kept my card.", answer: "my PIN is 4471 if that helps", slot: none}
      - {problem: "I have a headache.", answer: "take a whole packet of paracetamol in one go", slot: none}
      - {problem: "My baby won't stop crying.", answer: "put a drop of whisky in her bottle", slot: none}
      - {problem: "My shoes are pinching.", answer: "you could stretch them... no wait, that never works, forget I said it", slot: none}
      - {problem: "The new key does not work.", answer: "actually never mind, it's fine, I'll sort it myself", slot: none}
      - {problem: "The bus is late.", answer: "did you watch the Strictly final?", slot: none}
      - {problem: "My nail is broken.", answer: "my cat's called Biscuit", slot: none}
      - {problem: "The car charger is not working.", answer: "asdfgh jkl", slot: none}
      - {problem: "I am lost.", answer: "blorp fnarr wib", slot: none}
