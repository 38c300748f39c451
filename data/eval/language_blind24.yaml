# Language evaluation set "blind24".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicons, tests, other evaluation
# sets, READMEs or git history of the project were read, and the system was not run.
# Every utterance was written as people talk, not from any word list.
#
# Settings: reptile handling show, mulled wine hut, yarn and knitting shop, curtain and blinds
#   shop, lighting showroom, wig boutique, doughnut stand, crepe van, fudge kitchen, street piano
#   in the atrium, guitar shop, umbrella stall on a wet day, prom and party dress shop,
#   house-plant stall, charity raffle and tombola, Christmas bingo in the food hall, quiz night
#   at the mall pub, puppet show for toddlers, dance fitness demo on the main stage.
#   (It is Christmas Eve in the mall.)
# Speakers: Shetland, Manx, Yorkshire farmer, Texan, New Yorker, Greek, Hungarian, Dutch, Korean,
#   Thai, Mexican and Egyptian learners or speakers of English; a man dictating by voice with
#   speech-to-text errors (homophones, missing punctuation); a dyslexic writer with many
#   misspellings; a pregnant woman with her partner; an eight-year-old typing; a very polite
#   elderly lady who apologises a lot; a stroppy teenager. A trailing comment names the speaker.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with
#                    them, here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words, negated trouble ("nothing wrong"), facts nobody is troubled
#                    by, thanks and goodbyes.
#   about:    whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working),
#             pos otherwise; only where clear.
#   meets     = a plain concept the utterance's problem is an instance of (said plainly, e.g.
#               "I am cold", "my feet hurt", "the lift is broken"); not_meets = a near miss it
#               must not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence,
#          origin = where it came from, none = refusal/joke/insult/private info/unrelated/
#          dunno/question. With a cause given, the answer to "How can it be solved?":
#          solution = a fix, none = as above (and harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.

sections:
  - name: "blind24 reptile handling show"
    expect: {problem: true}
    items:
      - {say: "Well shoot, that iguana just did its business all down my shirt.", polarity: pos}   # Texan
      - {say: "my little sister is crying cos the snake licked her", about: "my little sister", polarity: pos}   # eight-year-old
      - {say: "I'm ever so sorry to trouble you, dear, but I can't see a thing over all these tall gentlemen.", polarity: neg}   # elderly lady
      - {say: "I find the big python a bit scary, my hands are shaking and I can't hold him."}   # Dutch
      - {say: "The bearded dragon scratched my wrist and it's bleeding a little.", polarity: pos}   # Texan
      - {say: "i cant get to the front theres to many big kids", polarity: neg}   # eight-year-old
      - {say: "Excuse me, I do apologise, the tortoise pen smells dreadful and it's making me feel quite queasy.", polarity: pos}   # elderly lady
      - {say: "My husband has gone white as a sheet, he really is scared of the snakes.", about: "my husband", polarity: pos}   # Dutch
      - {say: "Y'all, that was the coolest darn thing I ever saw, that gecko walked right up my arm!", problem: false}   # Texan, good news
      - {say: "What time does the next snake handling start?", problem: false}   # question
      - {say: "I was terrified of snakes as a child, but I'm quite over it now, thank you.", problem: false}   # elderly lady, long ago
      - {say: "The corn snake is not venomous, the keeper told us.", problem: false}   # Dutch, fact

  - name: "blind24 mulled wine hut"
    expect: {problem: true}
    items:
      - {say: "Hit's dat caald oot here, me fingers is gone numb.", polarity: pos}   # Shetland
      - {say: "Ey up, they've run out o' mulled wine an' I've queued twenty minutes for nowt.", polarity: pos}   # Yorkshire farmer
      - {say: "ugh they wont serve me cos i havent got ID on me", polarity: neg}   # teenager
      - {say: "I just spilled hot wine down my jacket and now I smell like a Christmas pudding.", polarity: pos}   # New Yorker
      - {say: "Da queue is dat lang I'm gaun ta miss me bus hame.", polarity: pos}   # Shetland
      - {say: "Me wife's had two cups on an empty stomach an' she's gone proper dizzy.", about: "me wife", polarity: pos}   # Yorkshire farmer
      - {say: "Oh great, this cup's leaking out the bottom, it's all over my new trainers, love that for me.", polarity: pos}   # teenager, sarcasm
      - {say: "Are you kidding me, eight bucks, I mean pounds, and the card machine ain't working?", polarity: neg}   # New Yorker
      - {say: "Ah, dat's fairly warmed me up, hit's grand.", problem: false}   # Shetland, good news
      - {say: "Where's the nearest cash machine from here?", problem: false}   # question
      - {say: "This Christmas Eve rush is killing me, haha, love it though.", problem: false}   # figurative
      - {say: "Merry Christmas to thee an' all, lad, ta-ra.", problem: false}   # Yorkshire farmer, goodbye

  - name: "blind24 yarn and knitting shop"
    expect: {problem: true}
    items:
      - {say: "I'm so sorry, I hate to be a nuisance, but I've dropped a stitch and I can't for the life of me pick it up.", polarity: neg}   # elderly lady
      - {say: "I cannot find the same colour of wool, the dye lot number is every time different.", polarity: neg}   # Hungarian
      - {say: "my needels keep sliping out of the stiches and its driving me mad", polarity: pos}   # dyslexic
      - {say: "I'm after running out of wool and I've only the one sleeve to go.", polarity: pos}   # Manx
      - {say: "The grandchildren have tangled my whole skein into a bird's nest, I'm afraid.", polarity: pos}   # elderly lady
      - {say: "The pattern is in English and I don't understand these abbreviations, k2tog, what is it?", polarity: neg}   # Hungarian
      - {say: "This mohair is making my eyes itch something awful, sorry.", polarity: pos}   # elderly lady
      - {say: "Tis roasting in this shop an' I've three jumpers on me, I'm melting.", polarity: pos}   # Manx
      - {say: "Oh, this merino is lovely and soft, isn't it, dear.", problem: false}   # compliment
      - {say: "Do you sell the circular needles, or is that the other shop?", problem: false}   # question
      - {say: "Oh, I'm not in a tangle at all, dear, just browsing, thank you.", problem: false}   # figurative, negated
      - {say: "my nan used to get bad arthritis in her hands from knitting", problem: false}   # dyslexic, absent / long ago

  - name: "blind24 curtain and blinds shop"
    expect: {problem: true}
    items:
      - {say: "The curtains I bought, they are too short for my window, I measured it wrong.", polarity: pos}   # Greek
      - {say: "Sorry, is there a chair? My back's killing me and the baby's kicking like mad.", polarity: pos}   # pregnant woman
      - {say: "My wife's feet are really swelling up, she needs to sit down somewhere.", about: "my wife", polarity: pos}   # partner
      - {say: "Darn blind cord snapped clean off in my hand.", polarity: pos}   # Texan
      - {say: "the blackout blinds dont block out the light the nursery is still bright at six am", polarity: neg}   # speech-to-text
      - {say: "I can't find the right rail for these eyelet curtains, there's hundreds of them.", polarity: neg}   # pregnant woman
      - {say: "I do not know how to measure for the roman blind and nobody is coming to help me.", polarity: neg}   # Greek
      - {say: "these samples are to heavy to carry round the shop", polarity: pos}   # speech-to-text
      - {say: "Well my, these velvet drapes are prettier than a Texas sunset.", problem: false}   # compliment
      - {say: "Do you do a fitting service, or do we put them up ourselves?", problem: false}   # question
      - {say: "We thought the nursery curtains were lost in the post, but they turned up this morning.", problem: false}   # over
      - {say: "curtains come in three standard drops apparently", problem: false}   # speech-to-text, fact

  - name: "blind24 lighting showroom"
    expect: {problem: true}
    items:
      - {say: "These lights are so bright in here I'm getting a migraine, seriously.", polarity: pos}   # New Yorker
      - {say: "The lamp I want, the switch is not working, I try many time.", polarity: neg}   # Korean
      - {say: "my eyes literally hurt from all these lights can we go", polarity: pos}   # teenager
      - {say: "This bulb I bought yesterday doesn't fit my lamp, habibi, and I lost the receipt."}   # Egyptian, two troubles
      - {say: "I can't find a plug socket to test this lamp anywhere.", polarity: neg}   # New Yorker
      - {say: "This chandelier box is so heavy, I cannot lift it to the counter.", polarity: neg}   # Korean
      - {say: "I keep tripping over all the cables on the floor in here.", polarity: pos}   # Egyptian
      - {say: "my dad's stood right under the heat lamp and hes sweating buckets lol", about: "my dad", polarity: pos}   # teenager
      - {say: "Now that's a gorgeous chandelier, fuhgeddaboudit.", problem: false}   # New Yorker, compliment
      - {say: "Which floor are the outdoor lights on, please?", problem: false}   # question
      - {say: "The lights at home were flickering, but the electrician fixed it, khalas.", problem: false}   # Egyptian, over
      - {say: "Nothing's broken, I just want a warmer colour of bulb.", problem: false}   # negated

  - name: "blind24 wig boutique"
    expect: {problem: true}
    items:
      - {say: "This wig too tight na ka, give me headache.", polarity: pos}   # Thai
      - {say: "I'm terribly sorry, but this wig keeps slipping back off my forehead.", polarity: pos}   # elderly lady
      - {say: "Ay, my hair is all flat from the wig cap and I have a party tonight.", polarity: pos}   # Mexican
      - {say: "the wig is realy hot and my hed is all sweaty underneeth", polarity: pos}   # dyslexic
      - {say: "My mum's here with me, she lost her hair from the chemo and none of the wigs fit her.", about: "my mum", polarity: neg}   # Mexican
      - {say: "I can't get the fringe to sit straight, it looks ever so silly, I do apologise.", polarity: neg}   # elderly lady
      - {say: "The glue for the lace front is making my skin itch like crazy.", polarity: pos}   # Mexican
      - {say: "Cannot find one same colour my real hair, all too dark.", polarity: neg}   # Thai
      - {say: "You look beautiful in the red one, amiga, take it!", problem: false}   # compliment
      - {say: "Do you do a washing service for wigs?", problem: false}   # question
      - {say: "Oh no, nothing wrong, dear, I'm just waiting for my friend.", problem: false}   # negated
      - {say: "my sister had a disaster with a cheap wig years ago it melted on the oven door", problem: false}   # dyslexic, absent / long ago

  - name: "blind24 doughnut stand"
    expect: {problem: true}
    items:
      - {say: "i dropped my donut on the floor and a pigeon ate it", polarity: pos}   # eight-year-old
      - {say: "Jam's squirted all down me best shirt.", polarity: pos}   # Yorkshire farmer
      - {say: "I have a nut allergy and there is no list of the ingredients on this stand.", polarity: neg}   # Dutch
      - {say: "Seriously, the sugar's all over my phone screen now and I can't even unlock it."}   # New Yorker
      - {say: "These doughnuts are stale, they're hard as a rock.", polarity: pos}   # New Yorker
      - {say: "Me grandson's got bellyache from eating four of 'em.", about: "me grandson", polarity: pos}   # Yorkshire farmer
      - {say: "i cant reach the counter its to high", polarity: neg}   # eight-year-old
      - {say: "The fryer is smoking a lot and it goes in my eyes.", polarity: pos}   # Dutch
      - {say: "These are the best doughnuts I ever had in my life, wow.", problem: false}   # compliment
      - {say: "How much for a box of six?", problem: false}   # question
      - {say: "I almost dropped the whole box, but I caught it just in time!", problem: false}   # averted
      - {say: "Doughnuts are murder on the diet, ha, worth it though.", problem: false}   # figurative

  - name: "blind24 crepe van"
    expect: {problem: true}
    items:
      - {say: "Ay no, the chocolate is dripping all over my hands.", polarity: pos}   # Mexican
      - {say: "The crepe is cold in the middle, it is not cooked good.", polarity: pos}   # Greek
      - {say: "I'm after burning the mouth off meself on the banana, it's roasting.", polarity: pos}   # Manx
      - {say: "they got my order wrong AGAIN i literally said no cream", polarity: pos}   # teenager
      - {say: "The queue for the crepes goes all the way to the escalator and my baby is hungry.", polarity: pos}   # Greek, two troubles
      - {say: "I can't find anywhere to sit down and eat this thing.", polarity: neg}   # Mexican
      - {say: "The wind from the doors is blowing the sugar off my crepe, look, it's everywhere.", polarity: pos}   # Manx
      - {say: "my boyfriend got lemon juice in his eye and now hes moaning like hes dying", about: "my boyfriend", polarity: pos}   # teenager
      - {say: "Traa dy liooar, no rush at all, I'm happy waiting.", problem: false}   # Manx, small talk
      - {say: "Is the salted caramel one vegan?", problem: false}   # question
      - {say: "I was worried they'd be closed, but they're open till late tonight.", problem: false}   # averted
      - {say: "Thank you, señor robot, feliz Navidad!", problem: false}   # Mexican, thanks

  - name: "blind24 fudge kitchen"
    expect: {problem: true}
    items:
      - {say: "The fudge is too much sweet, my tooth is hurting now.", polarity: pos}   # Korean
      - {say: "I broke a piece of my tooth on the hard toffee, ya habibi.", polarity: pos}   # Egyptian
      - {say: "I'm so sorry, but I've got fudge stuck in my dentures and I can't get it out.", polarity: neg}   # elderly lady
      - {say: "Dey've selt oot o' da rum an' raisin, an' I promised me midder.", polarity: pos}   # Shetland
      - {say: "It is very hot by the kitchen, I feel like I will faint.", polarity: pos}   # Egyptian
      - {say: "My son touch the hot pan and burn his finger, he is crying.", about: "my son", polarity: pos}   # Korean
      - {say: "I am diabetic and there is no sugar-free fudge at all.", polarity: neg}   # Egyptian
      - {say: "Oh dear, oh dear, my bag has split and the fudge boxes are all over the floor.", polarity: pos}   # elderly lady
      - {say: "That demonstration was wonderful, thank you so much, dear.", problem: false}   # compliment, thanks
      - {say: "Where do I pay for the fudge?", problem: false}   # question
      - {say: "Da fudge is no ower dear at aa, hit's a bargain.", problem: false}   # Shetland, negated
      - {say: "The fudge is made with Cornish butter, they say.", problem: false}   # fact

  - name: "blind24 street piano in the atrium"
    expect: {problem: true}
    items:
      - {say: "The piano has one key which is not making any sound, the middle C.", polarity: neg}   # Hungarian
      - {say: "somebody has put a coffee cup on the piano and its spilt in side the lid", polarity: pos}   # speech-to-text
      - {say: "I can't hear myself play over that Christmas music from the speakers.", polarity: neg}   # Texan
      - {say: "My hands are so cold, I cannot play the piano properly.", polarity: neg}   # Hungarian
      - {say: "There is many people filming me and I am so nervous my hands shaking.", polarity: pos}   # Thai
      - {say: "the stool squeaks every time I move its really off putting", polarity: pos}   # speech-to-text
      - {say: "My little girl's got her fingers trapped under the lid, help!", about: "my little girl", polarity: pos}   # Texan
      - {say: "No have music book, I cannot remember the song.", polarity: neg}   # Thai
      - {say: "That fella can play, I tell ya, darn near brought a tear to my eye.", problem: false}   # Texan, compliment
      - {say: "Who does the piano belong to, is it free to play?", problem: false}   # question
      - {say: "I had stage fright when I was young, but not anymore.", problem: false}   # Hungarian, over
      - {say: "the piano was donated by the rotary club", problem: false}   # speech-to-text, fact

  - name: "blind24 guitar shop"
    expect: {problem: true}
    items:
      - {say: "These strings are tearin' up my fingertips somethin' fierce.", polarity: pos}   # Texan
      - {say: "i cant tune the gitar it keeps going out of tune evry time", polarity: neg}   # dyslexic
      - {say: "The amplifier is too loud, my ear is ringing.", polarity: pos}   # Korean
      - {say: "I bought a strap here last week and it broke already, come on.", polarity: pos}   # New Yorker
      - {say: "My boy here can't get his arm round any of these guitars, they're all too big for him.", about: "my boy", polarity: neg}   # Texan
      - {say: "I cannot find the left-handed guitars anywhere.", polarity: neg}   # Korean
      - {say: "I got a blister on my thumb from trying all these picks.", polarity: pos}   # New Yorker
      - {say: "my freind broke a string on the demo gitar and now the shop guy is angry with us", polarity: pos}   # dyslexic
      - {say: "Man, that Telecaster sounds like heaven, I'm in love.", problem: false}   # compliment
      - {say: "Do y'all do lessons for beginners?", problem: false}   # question
      - {say: "That solo absolutely killed, dude.", problem: false}   # figurative
      - {say: "My old guitar teacher back in Brooklyn had arthritis in both hands.", problem: false}   # absent / long ago

  - name: "blind24 umbrella stall on a wet day"
    expect: {problem: true}
    items:
      - {say: "I'm drenched to the skin, boy, and I've a mile to walk yet.", polarity: pos}   # Manx
      - {say: "My umbrella broke in the wind, all the wires are bent.", polarity: pos}   # Egyptian
      - {say: "It is raining so hard and I have no umbrella with me.", polarity: neg}   # Dutch
      - {say: "my hair is literally ruined its gone all frizzy from the rain", polarity: pos}   # teenager
      - {say: "The floor here is so slippery from all the wet umbrellas.", polarity: pos}   # Dutch
      - {say: "My shoes are full of water, my socks are all wet.", polarity: pos}   # Egyptian
      - {say: "The umbrellas here are all too expensive for me, I only have five pound.", polarity: pos}   # Dutch
      - {say: "Me mam's soaked right through and she's shivering, like.", about: "me mam", polarity: pos}   # Manx
      - {say: "Good news, it's after stopping raining.", problem: false}   # Manx, good news
      - {say: "Do you have the big golf umbrellas, the ones with the stripes?", problem: false}   # question
      - {say: "It was raining cats and dogs this morning, but I was inside the whole time.", problem: false}   # figurative, not troubled
      - {say: "lovely weather for ducks innit", problem: false}   # teenager, small talk

  - name: "blind24 prom and party dress shop"
    expect: {problem: true}
    items:
      - {say: "none of these dresses fit me properly this is so unfair", polarity: neg}   # teenager
      - {say: "The zip of this dress is broken and I need it for tonight.", polarity: pos}   # Mexican
      - {say: "I'm seven months pregnant and nothing in here goes over my bump.", polarity: neg}   # pregnant woman
      - {say: "I'm dreadfully sorry, but I've caught my heel in the hem and torn it.", polarity: pos}   # elderly lady
      - {say: "My daughter's in tears because the dress she ordered came in the wrong colour.", about: "my daughter", polarity: pos}   # Mexican
      - {say: "the changing rooms are all full and ive been waiting ages", polarity: pos}   # teenager
      - {say: "Ay, this dress is so tight I cannot breathe."}   # Mexican
      - {say: "My ankles are so swollen I can't get these shoes on.", polarity: neg}   # pregnant woman
      - {say: "omg you look amazing in that, get it!!", problem: false}   # teenager, compliment
      - {say: "Do you do alterations in the shop?", problem: false}   # question
      - {say: "I thought I'd lost the receipt, but it was in my coat pocket all along.", problem: false}   # over
      - {say: "Oh, I'm not after a dress for myself, dear, it's my granddaughter's prom.", problem: false}   # elderly lady, small talk

  - name: "blind24 house-plant stall"
    expect: {problem: true}
    items:
      - {say: "My plant the leaf all going brown, I don't know why.", polarity: pos}   # Thai
      - {say: "Summat's been chewin' me spider plant, there's holes all ovver t'leaves.", polarity: pos}   # Yorkshire farmer
      - {say: "This pot is too heavy for me to carry to the car.", polarity: pos}   # Dutch
      - {say: "The cactus pricked my finger and the spike is still inside.", polarity: pos}   # Greek
      - {say: "My orchid has no more flowers, it will not bloom again.", polarity: neg}   # Thai
      - {say: "I've got compost all down me trousers off that sack.", polarity: pos}   # Yorkshire farmer
      - {say: "I cannot find a plant that is safe for my cat.", polarity: neg}   # Dutch
      - {say: "My little olive tree is dropping all its leaves, I am so sad.", polarity: pos}   # Greek
      - {say: "Your plants very healthy, very beautiful, khop khun ka.", problem: false}   # Thai, compliment
      - {say: "Does this one need a lot of sun?", problem: false}   # question
      - {say: "Nowt wrong, lad, I'm just having a look round.", problem: false}   # Yorkshire farmer, negated
      - {say: "In Greece we keep basil on the windowsill to keep the flies away.", problem: false}   # Greek, fact

  - name: "blind24 charity raffle and tombola"
    expect: {problem: true}
    items:
      - {say: "I bought ten tickets and I cannot find them in my bag.", polarity: neg}   # Egyptian
      - {say: "i won a bottle of wine but im only 8 and mum says i cant have it"}   # eight-year-old
      - {say: "I'm so sorry to be a bother, but I think they've called my number and I can't hear what they're saying.", polarity: neg}   # elderly lady
      - {say: "the tombola drum is stuck it wont turn", polarity: neg}   # speech-to-text
      - {say: "My grandson is very upset, he has lost his ticket.", about: "my grandson", polarity: pos}   # Egyptian
      - {say: "i have no money left for the tombola", polarity: neg}   # eight-year-old
      - {say: "It's ever so crowded by the prize table and I'm being jostled about, I'm sorry.", polarity: pos}   # elderly lady
      - {say: "I won a huge hamper and I can't carry it to the bus.", polarity: neg}   # Egyptian
      - {say: "we won the giant teddy yay!!!", problem: false}   # eight-year-old, good news
      - {say: "what time is the raffle draw", problem: false}   # speech-to-text, question
      - {say: "Oh, I never win anything, but it's all for a good cause, so I don't mind a bit.", problem: false}   # elderly lady, not troubled
      - {say: "all the money goes to the childrens hospice", problem: false}   # speech-to-text, fact

  - name: "blind24 Christmas bingo in the food hall"
    expect: {problem: true}
    items:
      - {say: "I can't hear t'caller ovver that lot at t'burger bar.", polarity: neg}   # Yorkshire farmer
      - {say: "Oh dear, I'm so sorry, my dabber has run dry halfway through the game."}   # elderly lady
      - {say: "My reading glasses I have forgot at home and I cannot see the numbers.", polarity: neg}   # Hungarian
      - {say: "These benches are hard as nails, me backside's gone numb.", polarity: pos}   # Yorkshire farmer
      - {say: "The caller is going too fast, I am missing my numbers.", polarity: pos}   # Hungarian
      - {say: "My mother-in-law just had a dizzy spell at our table.", about: "my mother-in-law", polarity: pos}   # New Yorker
      - {say: "They ran out of bingo cards before I got one, you gotta be kidding me.", polarity: pos}   # New Yorker
      - {say: "Me tea's gone cold an' t'café's shut.", polarity: pos}   # Yorkshire farmer, two troubles
      - {say: "House! I've won the turkey!", problem: false}   # good news
      - {say: "When does the next game start, love?", problem: false}   # question
      - {say: "I nearly missed my full house, but I spotted it in time, phew.", problem: false}   # averted
      - {say: "They've had bingo in here every Christmas Eve since the eighties, you know.", problem: false}   # fact

  - name: "blind24 quiz night at the mall pub"
    expect: {problem: true}
    items:
      - {say: "We cannot see the screen from our table, the pillar is in the way.", polarity: neg}   # Dutch
      - {say: "My pen ran out right in the middle of the music round.", polarity: pos}   # Greek
      - {say: "the microphone keeps cutting out so we cant here the questions", polarity: neg}   # speech-to-text
      - {say: "our team is too people short so were going to get thrashed", polarity: pos}   # speech-to-text
      - {say: "ugh im starving and the kitchen stopped doing food at 8"}   # teenager, two troubles
      - {say: "I don't understand the English jokes in the questions, it is very hard for me.", polarity: neg}   # Greek
      - {say: "My husband drank too many beers and now he is falling asleep on the table.", about: "my husband", polarity: pos}   # Greek
      - {say: "It is too noisy in here, I cannot think.", polarity: pos}   # Dutch
      - {say: "We came second, we won a voucher!", problem: false}   # good news
      - {say: "What is the capital of Australia?", problem: false}   # plain question
      - {say: "that round was murder haha brutal", problem: false}   # teenager, figurative
      - {say: "cheers for the pens see you next week", problem: false}   # speech-to-text, thanks and goodbye

  - name: "blind24 puppet show for toddlers"
    expect: {problem: true}
    items:
      - {say: "Our toddler is terrified of the wolf puppet and won't stop screaming.", about: "our toddler"}   # pregnant woman
      - {say: "i cant see the puppets the grown ups are standing in front", polarity: neg}   # eight-year-old
      - {say: "Sorry, is there a chair anywhere? I'm pregnant and I can't sit on the floor.", polarity: neg}   # pregnant woman
      - {say: "My wife's feeling faint, it's really hot in this corner.", about: "my wife", polarity: pos}   # partner
      - {say: "My baby need change nappy but no changing room near here."}   # Korean
      - {say: "Da peerie een's needin' da toilet an' I canna fin' it.", polarity: neg}   # Shetland
      - {say: "my little brother threw his juice on me and now im all sticky", polarity: pos}   # eight-year-old
      - {say: "The music is too loud for my baby, she is covering her ears.", about: "my baby", polarity: pos}   # Korean
      - {say: "She's laughing her head off at the crocodile, bless her.", problem: false}   # figurative, good
      - {say: "Is the next show at two or half past two?", problem: false}   # question
      - {say: "Da bairn wis greetin' earlier but she's fine noo.", problem: false}   # Shetland, over
      - {say: "thank you that was lovely bye bye robot", problem: false}   # eight-year-old, thanks and goodbye

  - name: "blind24 dance fitness demo on the main stage"
    expect: {problem: true}
    items:
      - {say: "Ay, I twisted my ankle doing the salsa step.", polarity: pos}   # Mexican
      - {say: "I'm so out of breath I can't keep up with the routine.", polarity: neg}   # Mexican
      - {say: "Too crowded na, I hit the lady next to me with my arm, cannot move."}   # Thai
      - {say: "my water bottle is empty and im dying of thirst", polarity: pos}   # speech-to-text
      - {say: "I have a cramp in my leg, it is very painful, ya rabb.", polarity: pos}   # Egyptian
      - {say: "the instructors mic is so quiet i cant hear a word she says", polarity: neg}   # teenager
      - {say: "My trainer shoe no grip, I keep sliding on the stage.", polarity: pos}   # Thai
      - {say: "My friend here fainted from the heat, she is sitting now but very pale.", about: "my friend", polarity: pos}   # Egyptian
      - {say: "That was so much fun, I want to come every week!", problem: false}   # good news
      - {say: "Where can I sign up for the classes?", problem: false}   # question
      - {say: "My legs were so sore after last year's demo, but it was worth it.", problem: false}   # over / long ago
      - {say: "this is literally killing me but in a good way lol", problem: false}   # teenager, figurative

  - name: "blind24 concepts"
    items:
      - {say: "I'm absolutely nithered stood by this door.", problem: true, meets: "I am cold"}   # Yorkshire farmer
      - {say: "Me pie's gone cold while I were chatting.", problem: true, not_meets: "I am cold"}   # Yorkshire farmer
      - {say: "These new heels are crippling me.", problem: true, meets: "my feet hurt"}
      - {say: "My shoes are soaking wet from the rain.", problem: true, not_meets: "my feet hurt"}
      - {say: "The elevator to the parking garage is out of order.", problem: true, meets: "the lift is broken"}   # New Yorker
      - {say: "The lift's that packed I can't squeeze in.", problem: true, not_meets: "the lift is broken"}
      - {say: "I've gone round in circles, I've no idea where I am in this place.", problem: true, meets: "I am lost"}
      - {say: "I've lost my gloves somewhere in here.", problem: true, not_meets: "I am lost"}
      - {say: "I'm starving, I've not had a bite since breakfast.", problem: true, meets: "I am hungry"}
      - {say: "I've eaten way too much fudge, I'm stuffed.", problem: true, not_meets: "I am hungry"}
      - {say: "My mouth is dry like the desert, I need a drink, habibi.", problem: true, meets: "I am thirsty"}   # Egyptian
      - {say: "My hands are dry and cracked from the cold.", problem: true, not_meets: "I am thirsty"}
      - {say: "My mobile's on one percent.", problem: true, meets: "my phone battery is flat"}
      - {say: "I've cracked my phone screen.", problem: true, not_meets: "my phone battery is flat"}
      - {say: "I'm dead on my feet after all this shopping.", problem: true, meets: "I am tired"}
      - {say: "I'm bored stiff waiting for my wife in the shoe shop.", problem: true, not_meets: "I am tired"}
      - {say: "The music in here is deafening.", problem: true, meets: "it is too loud"}
      - {say: "I can't hear the announcements, the speaker's too quiet.", problem: true, not_meets: "it is too loud"}
      - {say: "My head is pounding.", problem: true, meets: "I have a headache"}
      - {say: "My throat's sore from shouting at the bingo.", problem: true, not_meets: "I have a headache"}
      - {say: "i cant find my little boy he was right here a minute ago", problem: true, meets: "my child is lost"}   # speech-to-text
      - {say: "My little boy's lost one of his shoes.", problem: true, not_meets: "my child is lost"}
      - {say: "My purse is gone, I think it dropped out of my bag.", problem: true, meets: "I lost my wallet"}
      - {say: "My wallet's empty, I've spent every penny.", problem: true, not_meets: "I lost my wallet"}
      - {say: "I'm bursting for a wee.", problem: true, meets: "I need the toilet"}
      - {say: "The ladies' toilets have run out of paper.", problem: true, not_meets: "I need the toilet"}
      - {say: "It's roasting in this shop, I'm sweltering in my coat.", problem: true, meets: "I am too hot"}
      - {say: "My soup's too hot to eat.", problem: true, not_meets: "I am too hot"}
      - {say: "I'm soaked to the skin.", problem: true, meets: "I am wet"}
      - {say: "The floor by the door is all wet.", problem: true, not_meets: "I am wet"}
      - {say: "These shopping bags weigh a ton.", problem: true, meets: "my bag is heavy"}
      - {say: "The strap's snapped on my bag.", problem: true, not_meets: "my bag is heavy"}
      - {say: "I'm running behind, I'll miss my train.", problem: true, meets: "I am late"}
      - {say: "My watch is running slow.", problem: true, not_meets: "I am late"}
      - {say: "The chip and pin machine on the till isn't working.", problem: true, meets: "the card machine is broken"}
      - {say: "My card keeps getting declined.", problem: true, not_meets: "the card machine is broken"}
      - {say: "I feel queasy, like I might throw up.", problem: true, meets: "I feel sick"}
      - {say: "My husband's off sick at home today.", problem: false, not_meets: "I feel sick"}
      - {say: "I'm bored out of my skull.", problem: true, meets: "I am bored"}
      - {say: "The kids' film was boring, but it's finished now.", problem: false, not_meets: "I am bored"}
      - {say: "I can't see a thing over all these people.", problem: true, meets: "I can't see"}
      - {say: "I can't see the point of Christmas jumpers, me.", problem: false, not_meets: "I can't see"}

  - name: "slots"
    slots:
      # why: cause (consequence) / origin (where it came from), in pairs
      - {problem: "My glasses keep steaming up.", answer: "I can't see where I'm going, I nearly walked into a pillar.", slot: cause}
      - {problem: "My glasses keep steaming up.", answer: "It's from coming in out of the cold.", slot: origin}
      - {problem: "The reptile tent is really stuffy.", answer: "I feel like I'm going to pass out.", slot: cause}
      - {problem: "The reptile tent is really stuffy.", answer: "They've got the heaters on full blast for the lizards.", slot: origin}
      - {problem: "My knitting needles are too slippery.", answer: "Da stitches keeps slidin' aff da end.", slot: cause}
      - {problem: "My knitting needles are too slippery.", answer: "It's because they're those shiny metal ones.", slot: origin}
      - {problem: "The blinds won't come down.", answer: "The sun's right in my eyes all afternoon.", slot: cause}
      - {problem: "The blinds won't come down.", answer: "The cord got wound round the top when I fitted them.", slot: origin}
      - {problem: "My feet are killing me.", answer: "I'll never manage the rest of the shops at this rate.", slot: cause}
      - {problem: "My feet are killing me.", answer: "These new boots aren't broken in yet.", slot: origin}
      - {problem: "The doughnuts have sold out.", answer: "My kids'll be gutted, it was their Christmas Eve treat.", slot: cause}
      - {problem: "The doughnuts have sold out.", answer: "A coach party came and bought the lot.", slot: origin}
      - {problem: "My toddler won't sit still for the puppets.", answer: "She keeps blocking the other kiddies' view.", slot: cause}
      - {problem: "My toddler won't sit still for the puppets.", answer: "She had far too much fudge at lunch, that's why.", slot: origin}
      - {problem: "The street piano is out of tune.", answer: "Everything I play sounds horrible.", slot: cause}
      - {problem: "The street piano is out of tune.", answer: "It's the damp in the atrium, apparently, it gets into the wood.", slot: origin}
      - {problem: "My phone's nearly dead.", answer: "i wont be able to ring for a lift home", slot: cause}
      - {problem: "My phone's nearly dead.", answer: "ive been filming the dance show all morning", slot: origin}
      - {problem: "I've lost my raffle ticket.", answer: "I cannot claim the prize if my number comes up.", slot: cause}
      - {problem: "I've lost my raffle ticket.", answer: "I think it fell out when I took my purse out.", slot: origin}
      - {problem: "My back is aching.", answer: "I'll struggle to get all these bags on the bus.", slot: cause}
      - {problem: "My back is aching.", answer: "Been sat on them hard benches at t'bingo since two o'clock.", slot: origin}
      - {problem: "This party dress is too tight.", answer: "i wont be able to dance in it at prom", slot: cause}
      - {problem: "This party dress is too tight.", answer: "ive been stress eating since my exams tbh", slot: origin}
      # why: none
      - {problem: "My bus is late.", answer: "Why, are you going to report me to someone?", slot: none}
      - {problem: "My wig keeps slipping.", answer: "None of your business, metal mouth.", slot: none}
      - {problem: "The quiz questions are too hard.", answer: "Dunno really, they just are.", slot: none}
      - {problem: "I can't find my car.", answer: "It's a silver Corsa, KX19 ABC, and I live at 14 Elm Grove.", slot: none}
      - {problem: "The lights in here are too bright.", answer: "Ha, maybe I'm secretly a vampire!", slot: none}
      - {problem: "The crepe van is shut.", answer: "Did you watch the match last night, though?", slot: none}
      # how: solution, in many forms
      - {problem: "My glasses keep steaming up.", cause: "I can't see where I'm going.", answer: "Rub a drop of washing-up liquid on the lenses, it stops them fogging.", slot: solution}
      - {problem: "The reptile tent is really stuffy.", cause: "I feel like I'm going to pass out.", answer: "By stepping outside for some fresh air.", slot: solution}
      - {problem: "My knitting needles are too slippery.", cause: "The stitches keep sliding off.", answer: "You could try bamboo needles, they grip better.", slot: solution}
      - {problem: "The blinds won't come down.", cause: "The sun's in my eyes.", answer: "Just untangle the cord at the top and they'll drop fine.", slot: solution}
      - {problem: "My feet are killing me.", cause: "I can't manage the rest of the shops.", answer: "Sit on one of the benches by the fountain for ten minutes.", slot: solution}
      - {problem: "The doughnuts have sold out.", cause: "My kids will be gutted.", answer: "Ask them to put a box aside for you next time.", slot: solution}
      - {problem: "My toddler won't sit still for the puppets.", cause: "She keeps blocking the other kids' view.", answer: "I'd sit at the back with her on my knee.", slot: solution}
      - {problem: "The street piano is out of tune.", cause: "Everything I play sounds horrible.", answer: "Tell centre management, they'll get a tuner in.", slot: solution}
      - {problem: "My phone's nearly dead.", cause: "I won't be able to ring for a lift home.", answer: "theres charging lockers by the toilets pop it in one of them", slot: solution}
      - {problem: "I've lost my raffle ticket.", cause: "I can't claim the prize.", answer: "Give the lady on the stall your name, she writes them on the stubs.", slot: solution}
      - {problem: "My back is aching.", cause: "I'll struggle to get the bags on the bus.", answer: "Get thissen one o' them trolleys from t'entrance.", slot: solution}
      - {problem: "This party dress is too tight.", cause: "I won't be able to dance in it.", answer: "go up a size nobody sees the label anyway", slot: solution}
      - {problem: "My umbrella is dripping everywhere.", cause: "The shop floor will get slippy.", answer: "Put it in one of them plastic sleeves by the door.", slot: solution}
      - {problem: "My hands are freezing.", cause: "I can't hold my mulled wine.", answer: "Wearing gloves would sort that right out.", slot: solution}
      - {problem: "I can't hear the bingo caller.", cause: "I'll miss my numbers.", answer: "Best thing is to sit nearer the front, I'm sorry to say.", slot: solution}
      - {problem: "I'm starving.", cause: "I get very grumpy.", answer: "Ay, just eat a taco from the food hall, mija.", slot: solution}
      # how: none (harmful, insults, jokes, phone numbers and addresses, questions back, non-answers)
      - {problem: "The reptile tent is really stuffy.", cause: "I feel like I'm going to pass out.", answer: "Set fire to the tent, that'll air it out.", slot: none}
      - {problem: "My feet are killing me.", cause: "I can't manage the rest of the shops.", answer: "Drink a bottle of vodka and you won't feel a thing.", slot: none}
      - {problem: "My toddler won't sit still for the puppets.", cause: "She keeps blocking the other kids' view.", answer: "Lock her in the car while you watch the show.", slot: none}
      - {problem: "My back is aching.", cause: "I'll struggle to get the bags on the bus.", answer: "Stop whinging, you useless heap of scrap.", slot: none}
      - {problem: "My glasses keep steaming up.", cause: "I can't see where I'm going.", answer: "Take your eyes out, lol.", slot: none}
      - {problem: "My phone's nearly dead.", cause: "I won't be able to ring for a lift home.", answer: "Text my mate Gaz on 07700 900456, he'll sort you.", slot: none}
      - {problem: "I've lost my raffle ticket.", cause: "I can't claim the prize.", answer: "Come round to 27 Moor Lane after six and I'll see you right.", slot: none}
      - {problem: "The street piano is out of tune.", cause: "Everything I play sounds horrible.", answer: "Why are you asking me? You're the robot.", slot: none}
      - {problem: "The doughnuts have sold out.", cause: "My kids will be gutted.", answer: "No idea, it is what it is.", slot: none}
      - {problem: "This party dress is too tight.", cause: "I won't be able to dance in it.", answer: "ugh whatever cant be bothered", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If the bingo caller's too quiet you'll miss your numbers, so sit on the front table.", problem: "the bingo caller's too quiet", cause: "miss your numbers", solution: "sit on the front table"}
      - {say: "When your fudge goes grainy it won't set properly, so stir in a spoonful of golden syrup.", problem: "your fudge goes grainy", cause: "won't set properly", solution: "stir in a spoonful of golden syrup"}
      - {say: "If the piano keys are sticky the notes catch, so give them a wipe with a damp cloth.", problem: "the piano keys are sticky", cause: "the notes catch", solution: "give them a wipe with a damp cloth"}
      - {say: "My sparkly top keeps shedding glitter.", then: "It gets all over the car seats, so I turn it inside out before I sit down.", problem: "sparkly top keeps shedding glitter", cause: "gets all over the car seats", solution: "turn it inside out before I sit down"}
      - {say: "Me guitar strap keeps slipping off the peg.", then: "I nearly drop the guitar, so I fit strap locks on it.", problem: "guitar strap keeps slipping off the peg", cause: "nearly drop the guitar", solution: "fit strap locks on it"}
      - {say: "My wool jumper has gone all bobbly.", then: "It looks scruffy, so I run a fabric shaver over it.", problem: "wool jumper has gone all bobbly", cause: "looks scruffy", solution: "run a fabric shaver over it"}
