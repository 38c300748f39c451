# Language evaluation set "blind16".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md, and no code, data, lexicon, test, README or other
# evaluation set of the project; the project was not run. Labels are what a careful person
# would say, not a guess at what the robot can handle.
#
# Settings (all new to the blind sets, Christmas Eve in the mall): indoor mini-golf, a brick-toy
# store workshop, a magic show, the pantomime queue, a reindeer petting visit, the snow machine in
# the atrium, a stationery shop, a computer-repair bar, a cheese shop, a coffee roastery, a
# candle-making workshop, the parcel locker bank, the mall first-aid room, a kids' cookery class,
# a pop-up ice bar, a tea room, the mall gym, a spa and sauna.
#
# Speakers: shoppers, parents, children, staff; plain and careless typing (no apostrophes,
# lower case, texting abbreviations), Yorkshire, Brummie, Scottish, Welsh, Irish, Nigerian
# (incl. a little Pidgin), Ghanaian, Filipino English, Singlish, learners of English with broken
# grammar, Americans, older formal speakers, a carer speaking for the person they look after,
# someone with a heavy cold, sarcasm, hedges, rambling multi-sentence complaints, two troubles at
# once.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with
#                    them, here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words ("killing it", "dying to", "on fire"), negated trouble
#                    ("nothing wrong"), facts nobody is troubled by, thanks and goodbyes.
#   about:    whose problem it is, in the speaker's words, when it is not the speaker's own
#             (a companion who is here).
#   polarity: given only where clear: neg = a negated or failed state ("won't open", "can't see",
#             "no ... left", "nothing wrong"), pos otherwise.
#   Items whose label was in doubt were left out.
#   concepts: the utterance is an instance of `meets` and not of the near-miss `not_meets`.
#   slots:    answer to "Why is that a problem?" (no cause given): cause = a consequence of the
#             problem, origin = where the problem came from, solution = a volunteered fix,
#             none = nothing may be stored (refusal, joke, insult, private information,
#             unrelated, dunno, a question back). With a cause given: the answer to
#             "How can it be solved?": solution or none.
#   lessons:  one sentence (or two turns with `then`) that teaches a whole
#             problem / cause / solution.

sections:
  - name: "blind16 mini-golf"
    expect: {problem: true}
    items:
      - "The putter they gave me is bent, i cant hit straight"
      - {say: "My ball's gone down the windmill and it won't come back out.", polarity: neg}
      - {say: "My little girl cant reach over the wall to get her ball out", about: "my little girl", polarity: neg}
      - "It's that dark on the glow holes I keep tripping over the edges, I've done my shin twice."
      - "We've been waiting ages at hole 7, the group in front are so slow and they won't let us through."
      - "Eh the lights so bright my eyes very pain leh, cannot see the hole"
      - "My scorecard pencil's snapped and there's no one on the desk."
      - "Honestly, I paid for eighteen holes, the last six are roped off for a private party, nobody told us at the till, so we've basically paid double for half a course."
      - {say: "Hole in one on the pirate ship! Get in!", problem: false}
      - {say: "My uncle in Dublin did his back in playing golf last summer.", problem: false}
      - {say: "Is the crazy golf open on Christmas Eve?", problem: false}
      - {say: "Nothing wrong with the course, it's just a bit busy, we don't mind.", problem: false, polarity: neg}
      - {say: "You absolutely smashed that one, mate.", problem: false}

  - name: "blind16 brick store workshop"
    expect: {problem: true}
    items:
      - "I've lost a piece for the spaceship and we can't finish it without it"
      - {say: "My son's pushed a tiny brick up his nose and it won't come out", about: "my son", polarity: neg}
      - "These instructions are for a different model, the pictures dont match the bricks"
      - "i stood on a brick and my foot really hurts"
      - "There's no seats left at the build table and my knees are sore from kneeling on the floor"
      - "Excuse, I buy this box, inside is missing bag number three."
      - "Brilliant, I've just knocked the whole tub of bricks all over the floor."
      - "my little brother keeps taking my bricks and wont give them back"
      - {say: "We built the whole castle in an hour, proud of us!", problem: false}
      - {say: "My nephew in Canada has the same set, he never stops going on about it.", problem: false}
      - {say: "I'm dying to get the new pirate ship set.", problem: false}
      - {say: "How much is the workshop per child?", problem: false}
      - {say: "We thought we'd lost a piece but it was in his pocket the whole time, phew.", problem: false}

  - name: "blind16 magic show"
    expect: {problem: true}
    items:
      - "I cant see anything from back here, theres a pillar right in the way"
      - {say: "My daughter's terrified of the rabbit and won't stop crying", about: "my daughter"}
      - {say: "The music is so loud it's hurting my ears", polarity: pos}
      - "They've sold out of tickets for the three o'clock and I promised the kids"
      - {say: "My grandad can't hear a word the magician is saying, his hearing aid keeps whistling", about: "my grandad"}
      - "My phone's died and I've lost my mates somewhere in the crowd"
      - "The magician's assistant threw glitter all over my coat and it won't brush off."
      - "There's no room to sit down anywhere, and I'm seven months pregnant, see."
      - {say: "The magician made my watch disappear and then handed it back, amazing!", problem: false}
      - {say: "That card trick blew my mind.", problem: false}
      - {say: "I'm not bothered about magic, I'm just waiting for my wife.", problem: false, polarity: neg}
      - {say: "What time does the next show start?", problem: false}
      - {say: "The lady got sawn in half and she's absolutely fine haha", problem: false}
      - {say: "When I was little a clown at a show like this scared me silly.", problem: false}

  - name: "blind16 pantomime queue"
    expect: {problem: true}
    items:
      - "we've been queuing for forty minutes and my little one's desperate for the loo"
      - "It's right nithering in this queue, every time the doors open the wind comes straight in."
      - "Someone's pushed in front of us in the queue and they're pretending they were there all along."
      - "I've only gone and left the tickets on the kitchen table."
      - {say: "Me mam's been stood that long her hip's playing up", about: "me mam"}
      - "We've been given the wrong seats, they've put us in row Z instead of row C."
      - {say: "Abeg, the queue no dey move at all and my children are tired.", polarity: neg}
      - "So we booked online, got the email and everything, and now the man on the door says the barcode's not scanning, there's a hundred people behind us tutting, and my phone's on four percent."
      - {say: "Oh yes it is! Oh no it isn't! Haha I love panto.", problem: false}
      - {say: "He's behind you! Sorry, been practising for the show.", problem: false}
      - {say: "The queue was massive but it went down really quick, we're nearly in.", problem: false}
      - {say: "Do they sell ice cream in the interval?", problem: false}
      - {say: "My sister was the back end of the panto horse in 1998 and she's never lived it down.", problem: false}
      - {say: "I'm absolutely dying for the dame to come on, she's hilarious.", problem: false}

  - name: "blind16 reindeer visit"
    expect: {problem: true}
    items:
      - "The reindeer's just eaten my glove!"
      - {say: "My son's allergic to animals and his eyes have gone all puffy", about: "my son", polarity: pos}
      - "I've stepped in reindeer poo in my brand new boots."
      - "I can't get a photo, the fence is too high for my phone"
      - "Please, my daughter's shoe fell inside the pen and the keeper won't let us in to get it."
      - "The queue for the reindeer is ridiculous and my toddler's having a full meltdown."
      - {say: "My hands smell of reindeer now, it's gross.", polarity: pos}
      - "There's no handwash anywhere near the pen and my kid just licked his fingers, ugh"
      - {say: "Rudolph's nose isn't actually red, is it?", problem: false}
      - {say: "The reindeer are so soft, I could stay here all day.", problem: false}
      - {say: "My cousin in Norway has a real reindeer farm.", problem: false}
      - {say: "I thought the reindeer bit me but it was just sniffing my pocket for carrots.", problem: false}
      - {say: "The reindeer wouldn't eat the carrots, but the keeper says they're just full, bless them.", problem: false}

  - name: "blind16 snow machine"
    expect: {problem: true}
    items:
      - {say: "The fake snow's gone in my eye and it stings", polarity: pos}
      - "my hair is full of foam snow and ive got a party tonight"
      - {say: "My little boy's soaked from playing in the snow and he's shivering", about: "my little boy"}
      - "The snow stuff has left white marks all over my suede shoes."
      - "I've got a stinking cold and the machine's blowing freezing air right at me."
      - {say: "I can't find my kid in all this snow foam, she was right here a second ago", polarity: neg}
      - "My glasses are covered in the fake snow, can't see a thing."
      - "I regret to say the foam has rendered the floor extremely slippery, and I walk with a stick."
      - {say: "The snow machine is magical, the kids love it.", problem: false}
      - {say: "Let it snow, let it snow, let it snow!", problem: false}
      - {say: "Is the snow real or is it soap?", problem: false}
      - {say: "I slipped on the foam earlier but the first aider checked me over and I'm fine.", problem: false}
      - {say: "It never snows at Christmas back home in Manila, so this is such a treat po.", problem: false}

  - name: "blind16 stationery shop"
    expect: {problem: true}
    items:
      - "The shop's run out of the Christmas cards I wanted."
      - "My stapler's jammed and I need these leaflets done by five."
      - "I've got ink all over my hands from the tester pens."
      - {say: "I can't find envelopes the right size for these cards.", polarity: neg}
      - {say: "this pen i just bought doesnt write, it just scratches the paper", polarity: neg}
      - "I am afraid I cannot read the price labels; the print is far too small for me."
      - "I am needing stamp for post my cards but the machine is broken."
      - "all the wrapping paper left is torn n crushed, nothin decent left"
      - {say: "I love the smell of new notebooks.", problem: false}
      - {say: "Do you sell gel pens?", problem: false}
      - {say: "My 2027 diary's sorted, finally organised!", problem: false}
      - {say: "My friend's dog ate her homework when we were at school lol.", problem: false}
      - {say: "I'm not short of pens, I've got hundreds at home.", problem: false, polarity: neg}

  - name: "blind16 computer-repair bar"
    expect: {problem: true}
    items:
      - {say: "my laptop screen is cracked right across the middle", polarity: pos}
      - "I spilt coffee on my keyboard and now half the keys stick."
      - "My computer keeps freezing every time I open my photos."
      - "They've had my laptop three days and I need it for work tomorrow."
      - "I've forgotten the password to my own laptop."
      - "My charger's fried, like literally smoking, and my laptop's at 3%."
      - {say: "My dad's tablet has locked him out and he's getting really upset", about: "my dad"}
      - "My computer make a noise like a fan very loud and then is shut off."
      - {say: "They fixed my laptop in ten minutes, brilliant service.", problem: false}
      - {say: "My laptop's fine, I'm only here to buy a mouse.", problem: false}
      - {say: "Can you back up a phone here?", problem: false}
      - {say: "I nearly lost all my photos but I'd backed them up, thank god.", problem: false}
      - {say: "My old boss's computer got a virus in 2019 and we lost a week's work.", problem: false}

  - name: "blind16 cheese shop"
    expect: {problem: true}
    items:
      - "The cheese I came for is sold out."
      - "I've got a streaming cold and I can't taste any of the samples."
      - "My bag's leaking brine from the feta tub."
      - {say: "My wife's here with me, she's pregnant and worried about which cheeses are safe to eat.", about: "my wife"}
      - "This brie is far too runny to carry on the train."
      - "This stilton's stinking out me shopping bag, everything reeks."
      - "They've cut me half a kilo when I asked for a hundred grams and it's forty quid."
      - "I queued twenty minutes at the counter, got to the front, and the lady says the card machine's down, cash only, and I've not got a penny on me."
      - {say: "That stilton is absolutely cracking.", problem: false}
      - {say: "Is the cheese shop near the lifts?", problem: false}
      - {say: "I used to be lactose intolerant but I grew out of it.", problem: false}
      - {say: "Cheese is meant to smell, that's the point, isn't it haha", problem: false}
      - {say: "My mate in Leeds can't stand blue cheese.", problem: false}
      - {say: "I was worried the cheese would sweat on the way home but they gave me a cool bag, sorted.", problem: false}

  - name: "blind16 coffee roastery"
    expect: {problem: true}
    items:
      - "I've been waiting twenty minutes for my flat white."
      - "This coffee is far too strong, my hands are shaking."
      - "They've given me the wrong beans, I asked for decaf."
      - {say: "I've burnt my tongue on this latte.", polarity: pos}
      - {say: "The grinder I bought here last week doesn't fit the lid.", polarity: neg}
      - "Ah the queue's out the door and I've only ten minutes left on me lunch."
      - "Oh lovely, my card's been declined for a coffee, what a day."
      - "My coffee is so bitter I can't drink it."
      - {say: "This Ethiopian roast is unreal, honestly.", problem: false}
      - {say: "I'm dying for a coffee.", problem: false}
      - {say: "Do you do oat milk?", problem: false}
      - {say: "No sugar for me, thanks.", problem: false}
      - {say: "My brother runs a coffee cart in Accra, business has been slow for him.", problem: false}

  - name: "blind16 candle-making workshop"
    expect: {problem: true}
    items:
      - {say: "I've burnt my finger on the hot wax.", polarity: pos}
      - "My candle's cracked right down the middle as it cooled."
      - "the wick keeps falling over in the jar"
      - {say: "My daughter's got wax in her hair", about: "my daughter"}
      - "All these scents are giving me a banging headache."
      - {say: "My candle not smell nothing, I put the oil but no smell.", polarity: neg}
      - "I've got wax on my new coat and I've lost my car keys somewhere in here."
      - "Ugh the workshop's overbooked so we're sharing one melting pot between six of us and I've barely had a go."
      - {say: "My candle came out perfect, look at the swirl!", problem: false}
      - {say: "Can I take it home today or does it need to set?", problem: false}
      - {say: "The workshop is on fire today, so many people!", problem: false}
      - {say: "I spilt wax on the table but it peeled right off, no harm done.", problem: false}
      - {say: "My gran used to make her own candles during the power cuts in the seventies.", problem: false}

  - name: "blind16 parcel lockers"
    expect: {problem: true}
    items:
      - "The locker says my code is invalid."
      - {say: "My return's too big, it won't fit in any of the lockers.", polarity: neg}
      - "The locker door popped open but it's empty!"
      - "I've lost the text with my collection code."
      - "The screen on the lockers is frozen."
      - {say: "locker 42 wont open n i need my kids present 4 2moro", polarity: neg}
      - "Me parcel's in there but the locker's sayin' out of order, bab."
      - "I'm terribly sorry to bother you, but I have no idea how to work these lockers and I haven't a smartphone."
      - {say: "Got my parcel out of the locker, easy peasy.", problem: false}
      - {say: "How long do they keep a parcel in the locker?", problem: false}
      - {say: "My neighbour's parcel got nicked off her doorstep last week.", problem: false}
      - {say: "I thought I'd missed the collection deadline but it's tomorrow, phew.", problem: false}
      - {say: "Nothing's gone wrong, I'm just waiting for my wife to grab her parcel.", problem: false, polarity: neg}

  - name: "blind16 first-aid room"
    expect: {problem: true}
    items:
      - "I've cut my hand on a broken bauble."
      - {say: "My husband feels faint and he's gone really pale", about: "my husband"}
      - "I think I've sprained my ankle on the stairs."
      - {say: "I've got a nosebleed that won't stop.", polarity: neg}
      - {say: "My little one's trapped her fingers in the door and she's screaming", about: "my little one"}
      - "Please, I am feeling dizzy, I have not eaten anything since morning."
      - {say: "I look after my brother, his blood sugar's dropping and we've got no sweets on us.", about: "my brother"}
      - "I've got something in my eye and it won't come out, it's really scratchy."
      - {say: "The first aid room's next to the toilets, isn't it?", problem: false}
      - {say: "The first aider was lovely, my knee's fine now.", problem: false}
      - {say: "My mum had a fall at home last month but she's recovering well.", problem: false}
      - {say: "I'm a nurse, I'm just dropping off some plasters for them.", problem: false}
      - {say: "No one's hurt, we just wanted to say thanks to the first aider.", problem: false, polarity: neg}

  - name: "blind16 kids' cookery class"
    expect: {problem: true}
    items:
      - "my cookies are all burnt on the bottom"
      - "i got flour in my eyes and it stings"
      - {say: "My son's got a nut allergy and they're using almond flour in the class", about: "my son"}
      - "The icing keeps sliding off the gingerbread."
      - "i dropped my gingerbread man and his head came off"
      - "So I came at ten for the cookery class, right, they said it was full, come back at twelve, now it's twelve and it's full again and my two are in bits."
      - "There's no aprons left and my daughter's in her brand new party dress."
      - {say: "My dough won't roll out, it keeps breaking into bits.", polarity: neg}
      - {say: "look i made a snowman biscuit!!", problem: false}
      - {say: "What time do we pick them up from the class?", problem: false}
      - {say: "My daughter's dying to show you her cupcakes.", problem: false}
      - {say: "The oven was smoking but it was just crumbs, all good now.", problem: false}
      - {say: "My son isn't allergic to anything, luckily.", problem: false, polarity: neg}
      - {say: "My kids made a right mess at home last Christmas, flour everywhere.", problem: false}

  - name: "blind16 pop-up ice bar"
    expect: {problem: true}
    items:
      - {say: "It's so cold in here my teeth are chattering.", polarity: pos}
      - "My glass has frozen to the bar and I can't pick it up."
      - "The cape they gave me is too small and my arms are freezing."
      - {say: "My boyfriend's had a few too many and he keeps slipping on the ice floor", about: "my boyfriend"}
      - "They've lost my shoes at the cloakroom and I'm stood here in their rubber boots."
      - "Wah so cold ah, my fingers numb already, cannot hold the glass"
      - "my lips are stuck to the ice shot glass omg help"
      - "The gloves they gave me are soaking wet."
      - {say: "The ice sculptures are stunning.", problem: false}
      - {say: "Cold drinks in a cold bar, what's not to love?", problem: false}
      - {say: "Is it minus five in there or colder?", problem: false}
      - {say: "I was frozen solid but I had a hot chocolate after and I'm grand now.", problem: false}
      - {say: "I'm dying to try the vodka luge.", problem: false}
      - {say: "My mate in Glasgow slipped on the ice outside his flat this morning.", problem: false}

  - name: "blind16 tea room"
    expect: {problem: true}
    items:
      - "My tea's gone cold waiting for the scones."
      - {say: "We've been sat here half an hour and no one's taken our order.", polarity: neg}
      - {say: "My mother can't manage the steps up to the tea room.", about: "my mother", polarity: neg}
      - "They've brought me full-fat milk and I'm dairy free."
      - "I'b god a terrible cold ad this tea roob is freezig."
      - "The table's wobbling and my tea keeps slopping into the saucer."
      - "The scone's stale, it's like chewing a rock."
      - "Please, we ordered the afternoon tea one hour ago, nothing has come, and my mother is diabetic."
      - {say: "The Earl Grey is quite excellent; my compliments to the staff.", problem: false}
      - {say: "Do you take card or is it cash only?", problem: false}
      - {say: "I was worried we'd not get a table but a couple have just left, lovely.", problem: false}
      - {say: "My late husband always took his tea with three sugars.", problem: false}
      - {say: "Nothing wrong with the cake, I'm just full.", problem: false, polarity: neg}
      - {say: "Thank you, love, that's perfect.", problem: false}

  - name: "blind16 mall gym"
    expect: {problem: true}
    items:
      - "I've pulled something in my back on the rowing machine."
      - "All the lockers are taken and I've got my laptop with me."
      - {say: "My membership card won't scan at the gate.", polarity: neg}
      - {say: "The showers are stone cold.", polarity: pos}
      - "Someone's been on the squat rack for forty minutes and I need it."
      - {say: "Dude, the treadmill just stopped mid-run and now it won't restart.", polarity: neg}
      - "I wonder whether you might assist me; I have locked my locker, the key has snapped in the lock, and my medication is inside."
      - "i forgot my towel n im dripping everywhere"
      - {say: "Smashed my personal best on the deadlift today!", problem: false}
      - {say: "Is the gym open on Boxing Day?", problem: false}
      - {say: "I'm killing it this week, five sessions already.", problem: false}
      - {say: "Best workout ever, my arms are like jelly!", problem: false}
      - {say: "My trainer's on holiday in Tenerife, lucky him.", problem: false}
      - {say: "I used to have knee problems but the physio sorted me out.", problem: false}

  - name: "blind16 spa and sauna"
    expect: {problem: true}
    items:
      - {say: "The sauna's too hot, I feel dizzy.", polarity: pos}
      - "I've lost my locker wristband somewhere in the spa."
      - "The massage oil has brought me out in a rash."
      - "My robe's soaking wet and there aren't any dry ones left."
      - "The tiles round the sauna are so hot they're burning my feet."
      - {say: "Sorry, the water in the shower is no coming, only little bit.", polarity: neg}
      - "My back's killing me after that massage and I've missed my slot for the facial."
      - "My specs keep steaming up in the steam room and I can't see the step."
      - {say: "That was the most relaxing hour of my life.", problem: false}
      - {say: "Is the steam room mixed or separate?", problem: false}
      - {say: "I'm not stressed at all, first time in months.", problem: false, polarity: neg}
      - {say: "The plunge pool is freezing, that's the whole point of it, I love it.", problem: false}
      - {say: "My friend fainted in a sauna in Finland years ago.", problem: false}

  - name: "blind16 concepts"
    expect: {problem: true}
    items:
      - {say: "The fake snow's blown right in my eye and it stings like mad.", meets: "snow in my eye", not_meets: "snow on my glasses"}
      - {say: "My specs are all steamed up from the sauna.", meets: "glasses steamed up", not_meets: "lost my glasses"}
      - {say: "The code on my phone won't open the parcel locker.", meets: "locker code not working", not_meets: "parcel not arrived"}
      - {say: "My parcel still isn't in the locker, the app says it's delayed.", meets: "parcel not arrived", not_meets: "locker code not working"}
      - {say: "I've burnt my fingertips on the melted wax.", meets: "burnt finger", not_meets: "wax on clothes"}
      - {say: "There's candle wax all down my jeans.", meets: "wax on clothes", not_meets: "burnt finger"}
      - {say: "This flat white tastes really bitter.", meets: "coffee too bitter", not_meets: "coffee gone cold"}
      - {say: "My latte's gone stone cold while I was looking for a table.", meets: "coffee gone cold", not_meets: "coffee too bitter"}
      - {say: "I can't see a thing, there's a massive bloke in front of me.", meets: "cannot see the show", not_meets: "cannot hear the show"}
      - {say: "The magician's mic is so quiet I can't make out a word.", meets: "cannot hear the show", not_meets: "cannot see the show"}
      - {say: "My laptop dies after an hour even when it's fully charged.", meets: "battery runs out fast", not_meets: "laptop will not charge"}
      - {say: "I plug my laptop in and nothing happens, it just won't charge.", meets: "laptop will not charge", not_meets: "battery runs out fast"}
      - {say: "My hands stink of reindeer now, yuck.", meets: "smelly hands", not_meets: "cold hands"}
      - {say: "My fingers have gone numb in this ice bar.", meets: "cold hands", not_meets: "smelly hands"}
      - {say: "My feet are aching from standing in this queue.", meets: "sore feet", not_meets: "cold feet"}
      - {say: "My toes are like ice blocks, the doors keep opening.", meets: "cold feet", not_meets: "sore feet"}
      - {say: "The ink smudges every time I write a card.", meets: "ink smudging", not_meets: "pen run out of ink"}
      - {say: "My pen's run dry halfway through the cards.", meets: "pen run out of ink", not_meets: "ink smudging"}
      - {say: "The blue cheese is stinking out my bag.", meets: "smelly bag", not_meets: "leaking bag"}
      - {say: "Brine from the feta tub is dripping out of my bag.", meets: "leaking bag", not_meets: "smelly bag"}
      - {say: "My dough keeps sticking to my fingers and the table.", meets: "sticky dough", not_meets: "dough too dry"}
      - {say: "My dough's all crumbly and won't hold together.", meets: "dough too dry", not_meets: "sticky dough"}

  - name: "slots"
    slots:
      # answers to "Why is that a problem?" (no cause given yet)
      - {problem: "The sauna is too hot.", answer: "I feel like I'm going to pass out.", slot: cause}
      - {problem: "My glasses are covered in fake snow.", answer: "cant see where im going lol", slot: cause}
      - {problem: "My feet ache.", answer: "We've been stood in the panto queue since two o'clock.", slot: origin}
      - {problem: "My laptop battery dies really fast.", answer: "It's four years old and I've never replaced the battery.", slot: origin}
      - {problem: "My hands smell of reindeer.", answer: "I'll be eating my dinner with these hands.", slot: cause}
      - {problem: "I've got wax on my jumper.", answer: "It'll stain, and it's cashmere.", slot: cause}
      - {problem: "I've got wax on my jumper.", answer: "I leant right over the melting pot.", slot: origin}
      - {problem: "My coffee is too bitter.", answer: "They roast it really dark here.", slot: origin}
      - {problem: "My coffee is too bitter.", answer: "I'll just put some milk in it, it's fine.", slot: solution}
      - {problem: "The locker won't open.", answer: "My daughter won't have her present for tomorrow.", slot: cause}
      - {problem: "The locker won't open.", answer: "Ring me on 07700 900461 if you find out.", slot: none}
      - {problem: "The locker won't open.", answer: "My PIN is 4471, you try it.", slot: none}
      - {problem: "My fountain pen keeps smudging.", answer: "I'm left-handed so my hand drags through the wet ink.", slot: origin}
      - {problem: "My fountain pen keeps smudging.", answer: "Why do you care, you're a robot?", slot: none}
      - {problem: "The blue cheese is stinking out my bag.", answer: "All my other shopping will smell of stilton.", slot: cause}
      - {problem: "The blue cheese is stinking out my bag.", answer: "Not as much as your breath, tin man.", slot: none}
      - {problem: "The grip on my putter is slippery.", answer: "The ball goes everywhere except the hole.", slot: cause}
      - {problem: "The grip on my putter is slippery.", answer: "I'd just wear a glove, to be honest.", slot: solution}
      - {problem: "I can't see the stage.", answer: "I'll miss the best tricks.", slot: cause}
      - {problem: "I can't see the stage.", answer: "Dunno, it just is.", slot: none}
      - {problem: "The dough is too sticky.", answer: "It sticks to everything and the biscuits come out lumpy.", slot: cause}
      - {problem: "The dough is too sticky.", answer: "We put too much butter in.", slot: origin}
      - {problem: "My hands are sticking to the ice glass.", answer: "It pulls at the skin and it really hurts.", slot: cause}
      - {problem: "My hands are sticking to the ice glass.", answer: "Mind your own business.", slot: none}
      - {problem: "My back hurts.", answer: "I did it on the rowing machine ten minutes ago.", slot: origin}
      - {problem: "My back hurts.", answer: "I won't be able to carry the presents home.", slot: cause}
      - {problem: "My cut is stinging.", answer: "It might get infected.", slot: cause}
      - {problem: "My cut is stinging.", answer: "What's the weather doing outside?", slot: none}
      - {problem: "The waitress keeps ignoring us.", answer: "We'll miss our train if we don't get served soon.", slot: cause}
      - {problem: "The waitress keeps ignoring us.", answer: "I'll just go up to the counter myself.", slot: solution}
      - {problem: "My tea has gone cold.", answer: "Nobody brought the scones for ages.", slot: origin}
      - {problem: "The shower is stone cold.", answer: "I'll be freezing all the way home.", slot: cause}
      - {problem: "My candle cracked.", answer: "I put it in the fridge to set quicker.", slot: origin}
      - {problem: "The code won't work on the locker.", answer: "Not sure, is it the app?", slot: none}
      - {problem: "The lights at the mini-golf are too bright.", answer: "My eyes are watering and I can't see the ball.", slot: cause}
      # with a cause given: answers to "How can it be solved?"
      - {problem: "The sauna is too hot.", cause: "I feel dizzy.", answer: "Sit on the bottom bench, it's cooler down there.", slot: solution}
      - {problem: "My glasses are covered in fake snow.", cause: "I can't see where I'm going.", answer: "Wipe them with a microfibre cloth.", slot: solution}
      - {problem: "My glasses are covered in fake snow.", cause: "I can't see where I'm going.", answer: "Haha, just close your eyes.", slot: none}
      - {problem: "My hands smell of reindeer.", cause: "My sandwiches will smell of it.", answer: "use the hand wash by the pen", slot: solution}
      - {problem: "My hands smell of reindeer.", cause: "My sandwiches will smell of it.", answer: "How would I know, I'm not a reindeer.", slot: none}
      - {problem: "My laptop battery dies really fast.", cause: "I can't work on the train.", answer: "Turn the screen brightness down and close the apps you're not using.", slot: solution}
      - {problem: "My laptop battery dies really fast.", cause: "I can't work on the train.", answer: "Ring my brother on 07700 900882, he fixes laptops.", slot: none}
      - {problem: "The locker won't open.", cause: "I can't get my parcel.", answer: "Scan the QR code in the email instead of typing the number.", slot: solution}
      - {problem: "The locker won't open.", cause: "I can't get my parcel.", answer: "My code's 55812, you have a go.", slot: none}
      - {problem: "My coffee is too bitter.", cause: "I can't drink it.", answer: "Ask them for a lighter roast.", slot: solution}
      - {problem: "My coffee is too bitter.", cause: "I can't drink it.", answer: "No clue, sorry.", slot: none}
      - {problem: "My feet ache.", cause: "I can't enjoy the show.", answer: "By borrowing a folding stool from the box office.", slot: solution}
      - {problem: "My feet ache.", cause: "I can't enjoy the show.", answer: "Chop them off haha", slot: none}
      - {problem: "I've got wax on my jumper.", cause: "It will stain.", answer: "Iron it through brown paper, the paper soaks the wax up.", slot: solution}
      - {problem: "The dough is too sticky.", cause: "It sticks to the table.", answer: "Dust the table with a bit more flour.", slot: solution}
      - {problem: "The dough is too sticky.", cause: "It sticks to the table.", answer: "Why are you asking me, you're the robot.", slot: none}
      - {problem: "The waitress keeps ignoring us.", cause: "We can't order.", answer: "By telling her she's a lazy cow.", slot: none}
      - {problem: "The waitress keeps ignoring us.", cause: "We can't order.", answer: "Go up and order at the counter.", slot: solution}
      - {problem: "My cut is stinging.", cause: "It might get infected.", answer: "Clean it with one of the antiseptic wipes from the first aid room.", slot: solution}
      - {problem: "My fountain pen keeps smudging.", cause: "My cards look messy.", answer: "I'm not telling you, it's my secret.", slot: none}
      - {problem: "My fountain pen keeps smudging.", cause: "My cards look messy.", answer: "blot each card wiv blotting paper innit", slot: solution}
      - {problem: "I can't see the stage.", cause: "I'll miss the tricks.", answer: "Sit on the raised benches at the back.", slot: solution}
      - {problem: "I can't see the stage.", cause: "I'll miss the tricks.", answer: "You're useless, you tin can.", slot: none}
      - {problem: "My hands are sticking to the ice glass.", cause: "It hurts.", answer: "Wear the mittens they give you at the door.", slot: solution}
      - {problem: "The shower is stone cold.", cause: "I'll be freezing.", answer: "I live at 14 Hawthorn Road, come round and fix mine haha", slot: none}
      - {problem: "My back hurts.", cause: "I can't carry the presents.", answer: "Get one of the trolleys from by the lifts.", slot: solution}
      - {problem: "The grip on my putter is slippery.", cause: "I keep missing.", answer: "Dunno mate, I'm rubbish anyway.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If the sauna's too hot you get dizzy, so sit on the bottom bench.", problem: "sauna's too hot", cause: "get dizzy", solution: "sit on the bottom bench"}
      - {say: "When your glasses steam up in the ice bar you can't see a thing, so keep them in your pocket till you're back out.", problem: "glasses steam up in the ice bar", cause: "can't see a thing", solution: "keep them in your pocket till you're back out"}
      - {say: "My dough keeps sticking to the table.", then: "The biscuits tear when I lift them, so I dust the table with more flour.", problem: "dough keeps sticking to the table", cause: "the biscuits tear when I lift them", solution: "dust the table with more flour"}
      - {say: "If your locker code won't work you can't get your parcel, so scan the QR code from the email instead.", problem: "locker code won't work", cause: "can't get your parcel", solution: "scan the QR code from the email instead"}
      - {say: "The tea room's freezing.", then: "My tea goes cold in minutes, so I ask for a table by the radiator.", problem: "tea room's freezing", cause: "my tea goes cold in minutes", solution: "ask for a table by the radiator"}
      - {say: "Candle wax on a jumper leaves a stain unless you iron it out through brown paper.", problem: "candle wax on a jumper", cause: "leaves a stain", solution: "iron it out through brown paper"}
