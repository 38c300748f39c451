# language_blind10.yaml -- blind language evaluation set for Apprentice.
#
# Written 24 December 2026, blind: the author read only /work/shared/background.md and
# docs/dialogue-suite-format.md. No code, lexicon, data, other evaluation set, suite or test
# of the project was opened, and nothing was run on it except a plain YAML parse.
#
# Settings: Boxing Day sales crush, the big weekly supermarket shop, a sports shop and
# trainers, jewellery and watch repair, a trampoline park, an escape room, a pop-up
# Christmas market, wedding shopping.
# Speakers: a visitor with sensory overload, a deaf visitor, a blind visitor with a guide
# dog, a carer with an adult son, students, a security guard and a cleaner on shift, a
# runner and a cyclist, grandparents minding toddlers, someone on crutches, a diabetic
# feeling shaky, an American family, Australian, Welsh and Northern English speakers,
# texting style (no capitals, no apostrophes, "u", "ur", "pls", emoji), multi-sentence
# rambling complaints, problems said with no complaint word at all, and sarcasm.
#
# What counts as a problem: the speaker's own trouble, or the trouble of a companion who is
# here with them (child, parent, partner, friend, dog), here and now, of a kind a mall robot
# could help with (by directions, a tip, fetching help). Not a problem: good news and
# compliments, plain questions and directions, small talk, trouble that is already over or
# was averted, trouble of someone absent or long ago, trouble words used figuratively,
# negated trouble, and statements of fact that sound like trouble but are nobody's trouble.
#
# Slot labels: cause = a consequence that makes the problem a problem; origin = where the
# problem came from (answered to "Why is that a problem?"); solution = what to do about it;
# none = refusal, question, joke, insult, private information, unrelated remark, "dunno".

sections:

  # ------------------------------------------------------------------ problems

  - name: blind10 boxing day sales crush
    expect: {problem: true}
    items:
      - "It's absolutely rammed in here, I can't get anywhere near the tills."
      - "Someone's just elbowed me in the ribs going for the last telly."
      - "I've been stood in this queue since half six and it's barely moved."
      - "We've lost my sister somewhere in the crush at the front of the shop."
      - "The doors haven't even opened yet and I'm being squashed against the glass."
      - "There's no baskets left anywhere and my arms are full."
      - "My little girl keeps getting trodden on in this crowd."

  - name: blind10 supermarket big weekly shop
    expect: {problem: true}
    items:
      - "This trolley's got a mind of its own, it keeps veering left."
      - "I've filled a whole trolley and I've just realised my purse is at home."
      - "The eggs have smashed all over the bottom of my bag."
      - "They've moved everything round again and I can't find the tinned tomatoes anywhere."
      - "My bag's split and there's oranges rolling all over the floor by the doors."
      - "This shopping is way too heavy to carry to the bus stop."
      - "the shelf said £2 but it's charged me £3.50 at the till"

  - name: blind10 sports shop and trainers
    expect: {problem: true}
    items:
      - "These trainers are rubbing the back of my heel raw."
      - "They haven't got my size in any of the running shoes."
      - "My football boots have split down the side and I've got a match this afternoon."
      - "The sole's come away from my trainer and it flaps every time I take a step."
      - "I've been waiting ages for someone to bring the other shoe out from the back."
      - "None of these sports bras fit me properly."
      - "My son's grown out of his shin pads and he's got training straight after this."

  - name: blind10 jewellery and watch repair
    expect: {problem: true}
    items:
      - "My watch has stopped dead and I've no idea what time it is."
      - "The clasp on my necklace keeps coming undone."
      - "My engagement ring's stuck, I can't get it off and my finger's swelling up."
      - "The strap on my watch just snapped and it went skidding across the floor."
      - "The jewellers want three weeks to fix my bracelet and I need it for Saturday."
      - "This earring's gone green and my ear's really itchy."

  - name: blind10 trampoline park
    expect: {problem: true}
    items:
      - "My daughter's forgotten her grip socks and they won't let her on."
      - "I've gone over on my ankle on the big trampoline."
      - "The kids are dripping with sweat and there's nowhere to fill the water bottle."
      - "We booked the ten o'clock jump but the desk says they've got no booking for us."
      - "My son's bumped heads with another kid and he's got a massive lump."
      - "There's no seats left in the viewing area and I've been standing for an hour."
      - "My lad's lost a trainer in the foam pit."

  - name: blind10 escape room
    expect: {problem: true}
    items:
      - "We're going to be late for our escape room, the tram's stuck."
      - "My friend's having a panic attack in there, she hates small spaces."
      - "I've left my glasses in the locker and I can't read any of the clues."
      - "Half our group hasn't turned up and they won't let us start without six."
      - "They've double-booked our slot and the other lot are already inside."
      - "I've lost the key to the escape room lockers with my car keys in it."

  - name: blind10 christmas market
    expect: {problem: true}
    items:
      - "My hands are so cold I can't even get my purse open."
      - "The cobbles round the mulled wine stall are like glass, I nearly went flying."
      - "I've spilt mulled wine all down my white coat."
      - "The stall only takes cash and I haven't got a penny on me."
      - "I can't feel my toes, we've been stood out here for an hour."
      - "The bratwurst queue is enormous and the kids are starving."
      - "I've burnt my tongue on this hot chocolate."

  - name: blind10 sensory overload
    expect: {problem: true}
    items:
      - "The lights in here are too bright, it's like knives in my eyes."
      - "It's too loud, I need to get out, I can't think straight."
      - "My son's got his hands over his ears and he's rocking, the music's too much for him."
      - "Too many people are brushing past me in this queue and I'm starting to panic."
      - "The smell from the candle shop is making me feel sick."
      - "Everything's beeping and flashing and I can't cope with it."

  - name: blind10 deaf visitor
    expect: {problem: true}
    items:
      - "I'm deaf and the woman at the counter keeps talking to me through the screen."
      - "I can't hear the announcements at all."
      - "My hearing aid's whistling and I can't get it to stop."
      - "Nobody here knows sign language and I can't explain what I need."
      - "My hearing aid battery has died."
      - "I can't lip-read the man on the till because of his face mask."

  - name: blind10 blind visitor with guide dog
    expect: {problem: true}
    items:
      - "My guide dog's gone lame, he's holding his front paw up."
      - "Someone's left a sign board right in the middle of the walkway and I keep walking into it."
      - "I can't read any of the price labels, there's no braille or anything."
      - "My dog's desperate for a wee and I don't know where the nearest grass is."
      - "The café won't let my guide dog in."
      - "I'm partially sighted and I can't find the door to this shop, it's all glass."

  - name: blind10 carer with adult son
    expect: {problem: true}
    items:
      - "My son's twenty-four and autistic, and he's getting really agitated in this queue."
      - "There's no toilet here big enough for my son's wheelchair and me to help him."
      - "My lad's wandered off and he doesn't speak, I'm frantic."
      - "He needs his tablets at twelve and I've left them on the kitchen table."
      - "My son's wet himself and I haven't brought spare trousers."
      - "He's sat down on the floor and won't budge, and people are staring."

  - name: blind10 students
    expect: {problem: true}
    items:
      - "my laptop's on 3% and my essay's due at midnight"
      - "I've got four quid to last me till Friday."
      - "I can't get on the wifi and I need to submit my coursework in an hour."
      - "Left my student card in halls so they won't give me the discount."
      - "The machine in the print shop has jammed with my poster inside it."
      - "We've missed the last bus back to campus."
      - "I'm so hungover, the lights in here are unbearable."

  - name: blind10 staff on shift
    expect: {problem: true}
    items:
      - "I've been on my feet since six on security and my back's in bits."
      - "Someone's been sick by the escalator and I've got no mop bucket on this floor."
      - "My radio's dead and I can't reach the control room."
      - "I'm on my break and the staff room microwave's broken again."
      - "My hands are cracked and bleeding from the cleaning spray."
      - "I've just mopped here and people keep walking straight across it."

  - name: blind10 runner and cyclist
    expect: {problem: true}
    items:
      - "I've got a puncture and no pump."
      - "I'm soaked through from cycling here in the rain."
      - "My bike lock key has snapped off in the lock."
      - "My calf's cramped up, I can barely put weight on it."
      - "My chain keeps slipping off."
      - "I'm dripping with sweat from my run and I've got a meeting in twenty minutes."

  - name: blind10 wedding shopping
    expect: {problem: true}
    items:
      - "The wedding dress is two sizes too big and the wedding's in a fortnight."
      - "I can't find a tie anywhere that matches the bridesmaids' dresses."
      - "Our rings still haven't come in and we're getting married on Saturday."
      - "These heels are killing me and I've only had them on five minutes."
      - "The suit hire place has given my husband-to-be the wrong trousers."
      - "I've got a fake tan streak right down my arm and the wedding's tomorrow."
      - "I've dripped coffee on the veil I've just bought."

  - name: blind10 grandparents minding toddlers
    expect: {problem: true}
    items:
      - "My granddaughter's having a tantrum on the floor and I can't lift her with my back."
      - "I've got the little one for the day and I've come out without his nappies."
      - "The toddler's got chocolate everywhere and I've no wipes."
      - "I can't work out how to fold this pushchair to get it on the bus."
      - "He's climbed out of the trolley seat twice now, I'm worn out."
      - "My grandson's fallen asleep on me and he's a dead weight."
      - "The little one's put something in her mouth, I think it was a button."

  - name: blind10 crutches and injuries
    expect: {problem: true}
    items:
      - "These crutches are rubbing under my arms something awful."
      - "The escalator's the only way up to that shop and I'm on crutches."
      - "The rubber's come off the bottom of my crutch and it keeps skidding."
      - "I can't carry my bags and use my crutches at the same time."
      - "My knee's swollen right up since I slipped by the fountain."
      - "I've cut my hand on a broken glass shelf in that shop."

  - name: blind10 diabetic and feeling unwell
    expect: {problem: true}
    items:
      - "I'm diabetic and I've gone all shaky."
      - "My sugar's low and I haven't got any sweets on me."
      - "I've forgotten my insulin and I'm meant to be eating in half an hour."
      - "I feel really faint, I need to sit down somewhere."
      - "I've got a pounding headache from the heat in here."
      - "My husband's gone grey and sweaty and he's not making sense."

  - name: blind10 american family
    expect: {problem: true}
    items:
      - "Excuse me, our stroller just lost a wheel."
      - "My kids are freaking out, we can't find a restroom anywhere."
      - "My credit card keeps getting declined at the register and there's definitely money on it."
      - "We're totally turned around, we can't find the exit for the train station."
      - "My daughter has a nut allergy and there's no ingredients list on this fudge."
      - "My cell is dead and our ride is supposed to be texting me."
      - "Do you have a Band-Aid? My son skinned his knee real bad."

  - name: blind10 australian welsh and northern voices
    expect: {problem: true}
    items:
      - "Mate, I'm absolutely stuffed, been walking round this place for hours."
      - "Strewth, it's hot as in here, I'm sweating buckets."
      - "Me thongs have busted and I'm walking round barefoot."
      - "I'm tamping, the bus has gone without me and there's not another for an hour."
      - "I'm cwtching the baby to keep her warm, it's freezing by them doors."
      - "Eh up, I've gone and locked me keys in t'car."
      - "I'm proper mithered, I've lost me bus pass somewhere."
      - "It's nithering out there, I'm chilled to t'bone."

  - name: blind10 texting style
    expect: {problem: true}
    items:
      - "cant find the toilets pls help"
      - "my card wont go in the machine 😭"
      - "the ticket machine at the tram stop says out of order n i need a ticket"
      - "phone on 1% n i need to ring my mum"
      - "lost my mate cant get hold of her"
      - "im sooo cold omg"
      - "my nose is bleedin everywhere"
      - "starvin n no money lol"
      - "ive spilt coke all down my jeans 🙃"
      - "got a blister the size of a 50p on my heel"

  - name: blind10 rambling complaints
    expect: {problem: true}
    items:
      - "So I came in for one thing, right, one thing, a birthday card for my brother, and I've been round every shop on this floor and nobody sells cards any more, and now my parking's about to run out."
      - "Right, so. We got here at ten. The kids wanted the trampolines. Trampolines were full. Then the café was full. Now my youngest has wet himself and I haven't got a change of clothes. I'm done."
      - "I don't normally moan, but I've asked three people where the photo booth is, they've all sent me somewhere different, and I need a passport photo by four."
      - "Sorry, I know you're only a robot, but I've been sat on this bench twenty minutes because my legs won't carry me any further, and my daughter's in the changing rooms and her phone's got no signal."
      - "It started when the zip went on my coat this morning, then the heel came off my boot on the bus, and now I'm stood here in this draught with my coat flapping open and one shoe that clicks."
      - "My husband's gone to get the car and he's not answering, I've got all the bags, the baby's screaming, and I don't even know which exit he meant."

  - name: blind10 no complaint word
    expect: {problem: true}
    items:
      - "The machine ate my card."
      - "My lad's gone a funny colour."
      - "There's water coming through the ceiling onto the shoes."
      - "My bag's gone. It was right here on the chair."
      - "The change machine took my fiver and gave me nothing back."
      - "She's been in the toilets forty minutes and she's not answering the door."
      - "My ring's just gone down the drain by the fountain."
      - "The dog's eaten something off the floor and now he's drooling."
      - "The zip on my coat's come off in my hand."

  - name: blind10 sarcasm
    expect: {problem: true}
    items:
      - "Great, just great, the shoe shop's shut the one day I actually need it."
      - "Oh brilliant, the escalator's off again, love climbing these in heels."
      - "Fantastic. They've sold out of the exact coat I came in for."
      - "Wonderful service, this. Twenty minutes at the till and still nobody."
      - "Oh perfect, it's started snowing and I walked here in canvas trainers."
      - "Lovely, the only cash machine is out of order and the stall's cash only."

  # --------------------------------------------------------------- no problem

  - name: blind10 no problem good news and compliments
    expect: {problem: false}
    items:
      - "Got the last pair of trainers in my size, buzzing!"
      - "You're a very polite robot, aren't you?"
      - "The man at the watch kiosk did a lovely job on my grandad's old watch, it looks brand new."
      - "We escaped with two minutes to spare! Best escape room ever."
      - "This Christmas market is gorgeous, the lights are amazing."
      - "Found my wedding dress! First one I tried on. 😍"
      - "The staff at the trampoline park were dead helpful with our Jake."
      - "I love your little screen face."
      - "Everything in the sale was half price, I've saved a fortune."
      - "My daughter's just passed her driving test, we're out celebrating."
      - "That quiet room is a godsend, well done whoever thought of it."
      - "cheers robot ur a legend"
      - "The mince pies from that stall are unreal, honestly."
      - "We've had a really good day out, thank you."

  - name: blind10 no problem questions and directions
    expect: {problem: false}
    items:
      - "Where's the nearest cash machine?"
      - "What time does the Christmas market shut tonight?"
      - "Which floor is the sports shop on?"
      - "Do you know if the jewellers does engraving?"
      - "How do I get to the bus station from here?"
      - "Are dogs allowed in the shopping centre?"
      - "Is the trampoline park open on Boxing Day?"
      - "where's primark"
      - "Can you tell me where the escape room is?"
      - "Does anywhere here do alterations on wedding dresses?"
      - "Which way's the north entrance, love?"
      - "Is there a hearing loop at customer services?"
      - "How long does your battery last?"
      - "What's the name of that shop that sells the posh candles?"
      - "Is the supermarket open till ten tonight?"

  - name: blind10 no problem small talk
    expect: {problem: false}
    items:
      - "Hiya, what's your name?"
      - "Are you a boy robot or a girl robot?"
      - "Do you get Christmas off?"
      - "Merry Christmas to you!"
      - "How long have you been standing here?"
      - "My nan would love you."
      - "Can you dance?"
      - "We're just having a wander round, killing time before the film."
      - "I'm going to my sister's for Christmas dinner tomorrow."
      - "Do robots dream?"
      - "g'day mate, how ya going"
      - "Bore da! How are you this morning?"
      - "I've just popped in for a coffee and a browse."
      - "haha ur funny"
      - "Who's winning the football, do you know?"

  - name: blind10 no problem trouble over or averted
    expect: {problem: false}
    items:
      - "My watch strap broke this morning but the kiosk put a new pin in while I waited."
      - "I thought I'd lost my ring but it was in my coat pocket all along."
      - "We were running late but they held our escape room slot, so all good."
      - "My sugar dropped a bit earlier but I've had a juice and I'm right as rain now."
      - "The trampoline park was fully booked, but someone cancelled so we got in."
      - "I had a blister earlier, it's plastered up now and fine."
      - "Our Ellie went missing for a minute but security found her straight away."
      - "The card machine was down, but it's back up and I've paid."
      - "I was soaked when I came in but I've dried off under the hand dryer."
      - "My son was overwhelmed earlier but we sat in the quiet room and he's calm now."
      - "Nearly slipped on the ice outside, but I caught the railing just in time."
      - "I got a flat on the way here but I'd fixed it before I locked the bike up."
      - "the toilets were out of order earlier but theyre fine now"
      - "I forgot my grip socks but there was a spare pair in the car, phew."

  - name: blind10 no problem absent or long ago
    expect: {problem: false}
    items:
      - "My sister's car broke down in Leeds last week."
      - "When I was a kid I got lost in this very centre for a whole afternoon."
      - "My mate back in Sydney's got a broken leg."
      - "Years ago the roof in here used to leak every time it rained."
      - "My brother got food poisoning from a kebab last summer."
      - "Back in 2019 the Boxing Day sales here were carnage, someone broke their arm."
      - "My neighbour's dog bit the postman yesterday."
      - "At my old job the boss used to make us work Christmas Day."
      - "My cousin in Ohio lost her luggage on a flight last month."
      - "Last Christmas the market ran out of mulled wine on the first night."
      - "my flatmate failed her driving test again this morning, shes at home sulking"
      - "My grandad had his wallet pinched on holiday in Spain in the eighties."
      - "My son's teacher broke her wrist skiing at half term."
      - "The year we got married the venue flooded the night before."

  - name: blind10 no problem figurative trouble words
    expect: {problem: false}
    items:
      - "This song is killing me, I love it."
      - "I'm dying to try the churros from that stall."
      - "These trainers are fire 🔥"
      - "That escape room absolutely destroyed us and we loved every minute."
      - "I'm obsessed with this shop, it's a problem, haha."
      - "That jacket is sick, mate."
      - "The baby's a proper little monster, look at her grinning."
      - "This Christmas jumper is so ugly it hurts, I'm buying three."
      - "My gran is lethal at bingo."
      - "Those prices are criminal. Criminally cheap, I mean!"
      - "I'm up to my eyes in presents and I love it."
      - "This puzzle is doing my head in, it's brilliant."
      - "the cheese at that stall is wicked"
      - "My husband's a pain in the neck but I wouldn't swap him."

  - name: blind10 no problem negated trouble
    expect: {problem: false}
    items:
      - "I'm not cold at all, this coat's toasty."
      - "No, my feet don't hurt, these trainers are like slippers."
      - "I'm not lost, just browsing."
      - "We're not in any rush, take your time."
      - "My card worked fine, thanks."
      - "The kids aren't bothering me, honestly, they're having fun."
      - "My knee doesn't hurt today for once."
      - "I don't feel faint, I'm just resting my legs for a minute."
      - "Nothing's wrong, I'm just waiting for my wife."
      - "The dog isn't scared of the escalator, he's done it loads."
      - "No complaints here, everything's grand."
      - "its not too loud for me, i like the music"
      - "My hearing aid's not playing up today, thankfully."

  - name: blind10 no problem facts that sound like trouble
    expect: {problem: false}
    items:
      - "The Christmas market closes at nine on Christmas Eve."
      - "The trampoline park makes everyone wear grip socks."
      - "Watch batteries usually last about two years."
      - "They're closing the east entrance for repairs in January."
      - "Apparently only one in five groups gets out of that escape room in time."
      - "The fire alarm test is every Tuesday at ten."
      - "Sales staff work twelve-hour shifts on Boxing Day."
      - "Guide dogs aren't supposed to be stroked when they're working."
      - "Most wedding dresses need altering, the shop said that's normal."
      - "It's going to be minus three tonight, according to the forecast."
      - "They grit the cobbles at the market every morning because of the ice."
      - "The supermarket restocks overnight, so the shelves are emptiest by evening."

  # ----------------------------------------------------------------- concepts

  - name: blind10 concepts
    items:
      - {say: "my feet are absolutely wrecked from all this walking", meets: "sore feet", not_meets: "wet feet"}
      - {say: "I'm shaking like a leaf and sweating, I think my sugar's low", meets: "low blood sugar", not_meets: "being cold"}
      - {say: "the music in here is way too loud for my boy", meets: "too loud", not_meets: "too crowded"}
      - {say: "it's absolutely heaving in here, I can barely move", meets: "crowded", not_meets: "noisy"}
      - {say: "my watch has stopped again", meets: "watch not working", not_meets: "broken watch strap"}
      - {say: "I'm soaked to the skin after cycling over", meets: "wet", not_meets: "cold"}
      - {say: "I can't hear a word the announcer is saying", meets: "cannot hear", not_meets: "cannot see"}
      - {say: "we've no idea where we are, this place is a maze", meets: "lost", not_meets: "late"}
      - {say: "I'm absolutely parched", meets: "thirsty", not_meets: "hungry"}
      - {say: "the little one's flagging, she can hardly keep her eyes open", meets: "tired", not_meets: "bored"}
      - {say: "we're going to miss our escape room slot at this rate", meets: "late", not_meets: "lost"}
      - {say: "my crutch keeps skidding on this shiny floor", meets: "slipping", not_meets: "broken crutch"}
      - {say: "this queue hasn't moved in twenty minutes", meets: "long queue", not_meets: "crowded"}
      - {say: "my hands are like blocks of ice out at this market", meets: "cold hands", not_meets: "cold feet"}
      - {say: "my guide dog's really spooked by the fireworks", meets: "scared dog", not_meets: "hungry dog"}
      - {say: "these wedding shoes are pinching my toes", meets: "shoes too tight", not_meets: "shoes too big"}
      - {say: "my phone's about to die and I need it to get home", meets: "phone battery low", not_meets: "phone broken"}

  # ----------------------------------------------------------------- polarity

  - name: blind10 polarity
    items:
      - {say: "The card reader on that stall won't take contactless.", problem: true, polarity: neg}
      - {say: "My hearing aid isn't picking anything up.", problem: true, polarity: neg}
      - {say: "I can't find the way out of this place.", problem: true, polarity: neg}
      - {say: "The trolley won't come out of the bay.", problem: true, polarity: neg}
      - {say: "my watch doesnt work any more", problem: true, polarity: neg}
      - {say: "None of the hand dryers are working and my hands are dripping.", problem: true, polarity: neg}
      - {say: "My son can't stand the noise in here.", problem: true, polarity: neg}
      - {say: "The floor by the fountain is really slippery.", problem: true, polarity: pos}
      - {say: "It's so loud in here my ears are ringing.", problem: true, polarity: pos}
      - {say: "My ankle's swollen up like a balloon.", problem: true, polarity: pos}
      - {say: "The queue for the tills is massive.", problem: true, polarity: pos}
      - {say: "My trainers are soaking wet.", problem: true, polarity: pos}
      - {say: "I'm all shaky and clammy.", problem: true, polarity: pos}

  # ----------------------------------------------------------- whom it is about

  - name: blind10 whom it is about
    items:
      - {say: "My grandson's face has gone all blotchy.", problem: true, about: "my grandson"}
      - {say: "Our Dylan's got his finger stuck in the trampoline netting.", problem: true, about: "our Dylan"}
      - {say: "My husband's knee has locked and he can't straighten it.", problem: true, about: "my husband"}
      - {say: "My fiancée's in tears, the dress doesn't fit her.", problem: true, about: "my fiancée"}
      - {say: "My guide dog's paw is bleeding.", problem: true, about: "my guide dog"}
      - {say: "My son can't cope with the crowds, he's shaking.", problem: true, about: "my son"}
      - {say: "My flatmate's lost her bank card somewhere in the market.", problem: true, about: "my flatmate"}
      - {say: "The little one is burning up.", problem: true, about: "the little one"}
      - {say: "My wife feels faint, she needs to sit down.", problem: true, about: "my wife"}
      - {say: "My mum can't manage the escalator on her crutches.", problem: true, about: "my mum"}
      - {say: "Me mam's feet are killing her.", problem: true, about: "me mam"}
      - {say: "The kids are starving and the café's shut.", problem: true, about: "the kids"}
      - {say: "My bridesmaid's heel has snapped clean off.", problem: true, about: "my bridesmaid"}

  # -------------------------------------------------------------------- slots

  - name: slots
    slots:
      # cause: a consequence that makes it a problem
      - {problem: "The trampoline park is full until four.", answer: "The kids will get bored and start fighting.", slot: cause}
      - {problem: "My trainers have split at the toe.", answer: "My feet will get soaked when it rains.", slot: cause}
      - {problem: "My watch has stopped.", answer: "I won't know when to go for my train.", slot: cause}
      - {problem: "It's heaving in the sales.", answer: "I'll lose my kids in the crowd.", slot: cause}
      - {problem: "My hearing aid battery's dead.", answer: "I won't hear if they call my name.", slot: cause}
      - {problem: "My trolley has a wonky wheel.", answer: "It keeps crashing into people's ankles.", slot: cause}
      - {problem: "We're stuck in traffic and the escape room starts at six.", answer: "We'll lose the slot and the deposit.", slot: cause}
      - {problem: "I'm all shaky.", answer: "I might pass out if my sugar drops any more.", slot: cause}
      - {problem: "The wedding dress is too long.", answer: "She'll trip walking down the aisle.", slot: cause}
      - {problem: "The rubber's come off my crutch.", answer: "I'll slip over on the shiny floor.", slot: cause}
      - {problem: "It's so loud in here.", answer: "my son will have a meltdown", slot: cause}
      - {problem: "my phone's on 2%", answer: "cos i wont be able to get a taxi home", slot: cause}
      - {problem: "The cobbles at the market are icy.", answer: "Somebody's going to fall and break something.", slot: cause}
      # origin: where the problem came from
      - {problem: "My feet are in bits.", answer: "I've been walking round the sales since six this morning.", slot: origin}
      - {problem: "My son's really upset.", answer: "Because the hand dryers in the toilets are so loud.", slot: origin}
      - {problem: "I can't hear what anyone's saying.", answer: "The music in here is blaring.", slot: origin}
      - {problem: "My watch is running slow.", answer: "I dropped it in the sink last week.", slot: origin}
      - {problem: "My back's killing me.", answer: "I've been lifting my grandkids in and out of the trolley all morning.", slot: origin}
      - {problem: "My guide dog won't settle.", answer: "Because of the fireworks at the market earlier.", slot: origin}
      - {problem: "I'm soaked through.", answer: "I cycled here in the rain.", slot: origin}
      - {problem: "We're lost.", answer: "The signs by the escalators point the wrong way.", slot: origin}
      - {problem: "The trolley won't fit through the gate.", answer: "Because I've got the wide one with the child seat.", slot: origin}
      - {problem: "My ankle's swollen.", answer: "I went over on it at the trampoline park.", slot: origin}
      - {problem: "I feel dizzy.", answer: "I skipped lunch and I'm diabetic.", slot: origin}
      - {problem: "The queue hasn't moved.", answer: "cos theres only one till open", slot: origin}
      - {problem: "My laptop's dead.", answer: "Left my charger in halls.", slot: origin}
      # solution: what to do about it
      - {problem: "My feet are killing me.", cause: "I can't walk any further.", answer: "Sit on the benches by the fountain for ten minutes.", slot: solution}
      - {problem: "The noise is too much for my son.", answer: "You could get him some ear defenders.", slot: solution}
      - {problem: "My watch strap's broken.", cause: "My watch will fall off.", answer: "The kiosk by the exit can put a new pin in.", slot: solution}
      - {problem: "I feel shaky.", cause: "I might faint.", answer: "Have a sugary drink or a few jelly babies.", slot: solution}
      - {problem: "The trampoline park's fully booked.", answer: "Book online the night before.", slot: solution}
      - {problem: "I can't hear the staff at the till.", cause: "I'll pay for the wrong thing.", answer: "Ask them to write it down for you.", slot: solution}
      - {problem: "My crutches keep slipping.", answer: "Put new rubber tips on the ends.", slot: solution}
      - {problem: "It's too crowded.", cause: "My nan might get knocked over.", answer: "Come back after seven when it's quieter.", slot: solution}
      - {problem: "The trolley pulls to the left.", answer: "Just swap it for another one at the trolley bay.", slot: solution}
      - {problem: "My bike light's packed in.", cause: "I'll get pulled over riding home in the dark.", answer: "buy a cheap clip-on one at the sports shop", slot: solution}
      - {problem: "The dress is too long.", answer: "The alterations place upstairs can take the hem up.", slot: solution}
      - {problem: "I'm freezing at the market.", answer: "Grab a hot chocolate and stand by the braziers.", slot: solution}
      - {problem: "My guide dog is panting.", cause: "He'll get dehydrated.", answer: "By asking a café for a bowl of water.", slot: solution}
      # none: refusal, question, joke, insult, private info, unrelated, dunno
      - {problem: "The queue for the tills is huge.", answer: "Why do you care? You're a robot.", slot: none}
      - {problem: "My trainers are soaked.", cause: "My feet will get cold.", answer: "dunno mate", slot: none}
      - {problem: "My bike's got a puncture.", cause: "I can't ride home.", answer: "My number's 07700 900123, text me and I'll tell you.", slot: none}
      - {problem: "My son's lost his glove.", answer: "Mind your own business.", slot: none}
      - {problem: "I'm exhausted.", answer: "Ha, because I married my husband!", slot: none}
      - {problem: "The escalator's broken.", cause: "I can't get upstairs.", answer: "You're a useless heap of scrap.", slot: none}
      - {problem: "My watch has stopped.", answer: "What time is it, anyway?", slot: none}
      - {problem: "It's freezing by the doors.", answer: "Did you see the match last night?", slot: none}
      - {problem: "My hands are sore.", cause: "I can't carry the bags.", answer: "No idea, honestly.", slot: none}
      - {problem: "The wedding rings haven't arrived.", answer: "I'd rather not say.", slot: none}
      - {problem: "The machine ate my card.", cause: "I can't pay for anything.", answer: "My PIN's 4471 if you must know.", slot: none}
      - {problem: "I'm lost.", answer: "Is that a camera in your head?", slot: none}
      - {problem: "my laptops dying", cause: "ill lose my essay", answer: "shut up", slot: none}
