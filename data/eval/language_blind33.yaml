# Language set: blind33
# Written 2026-12-25, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, tests, other evaluation sets, READMEs or
# git history were read, and the system was not run. Every utterance was written fresh for this set,
# as people talk in a shopping mall on Christmas Day evening (the mall is open late).
#
# Settings (18): yoga studio, boxing gym, school uniform shop, indoor skydiving tunnel,
#   roller-skating rink, building society branch, bridal and suit shop, job advice desk,
#   bed and mattress showroom, tile and flooring samples, cookware demo kitchen, plant nursery stall,
#   sauna changing rooms, baby clothes shop, charity book sale, the mall roof garden in frost,
#   a stamp and coin collectors stall, the queue for tomorrow's Boxing Day sale.
#
# Speakers: Catalan, Mongolian, Lao, Igbo, Tanzanian Swahili, Xhosa, Flemish, Swiss German, Kazakh,
#   Bangladeshi Bengali, Samoan and Chilean speakers or learners of English; a Dublin taxi driver,
#   a Kerry farmer, a Fife miner's widow, an Edinburgh lawyer, a Cardiff student, a Lincolnshire
#   market trader, a Devon fisherman, a Baltimore crab cook ("hon"), a Chicago bus driver, a Bajan
#   grandmother; a dad with a stroppy toddler, a man recovering from a stroke who types slowly with
#   gaps, a woman with a heavy cold who writes as she sounds ("by dose is blocked"), a man who texts
#   in ALL CAPS, an overly precise engineer, a shy twelve-year-old, a goth teenager, a Christmas-Day
#   delivery driver on a break.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with them,
#                    here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words, negated trouble ("nothing wrong"), facts nobody is troubled by,
#                    thanks and goodbyes.
#   about: whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working), pos
#             otherwise; only where clear.
#   meets = a plain concept the utterance's problem is an instance of; not_meets = a near miss it must not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence, origin = where it
#          came from, none = refusal/joke/insult/private info/unrelated/dunno/question. With a cause
#          given, the answer to "How can it be solved?": solution = a fix, none = as above (and
#          harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.

sections:

  - name: "blind33 yoga studio"
    expect: {problem: true}
    items:
      - {say: "this mat keeps sliding about on the wooden floor evry time i go into a lunge", polarity: pos}
      - {say: "Perdó, the shower in the yoga changing room has no hot water, only cold", polarity: neg}
      - {say: "My knees is hurting on this hard floor, the mat they give is too thin for me", polarity: pos}
      - {say: "Ach, I booked the half seven class and ma name's no on the list, the lassie says it's full", polarity: neg}
      - {say: "me wife's after pullin a muscle in the pigeon pose, she's hobblin round the place", about: "me wife", polarity: pos}
      - {say: "I CANT FIND THE YOGA STUDIO ANYWHERE, WHAT FLOOR IS IT ON", polarity: neg}
      - {say: "the incense they burn in there is giving me the most vile headache", polarity: pos}
      - {say: "um my water bottle leaked on my mat and now its really slippy", polarity: pos}
      - {say: "by dose is so blocked I cad't do ady of the breathig exercises", polarity: neg}
      - {say: "Hon, the gal next to me keeps whackin me with her arms, I got no room at all"}
      - {say: "What time does the gentle yoga start tonight, is it eight?", problem: false}
      - {say: "This morning I was so stiff, but after the class I feel like new person", problem: false}
      - {say: "Namaste, and thank you, was a lovely class", problem: false}
      - {say: "My sister in Girona hurt her ankle doing yoga, two years ago now", problem: false}

  - name: "blind33 boxing gym"
    expect: {problem: true}
    items:
      - {say: "The loan gloves here stink like old socks, proper rank they are, like", polarity: pos}
      - {say: "My wraps dey unroll in the middle of the round, every single time o", polarity: pos}
      - {say: "My son here has a nosebleed from the sparring and it won't stop", about: "my son"}
      - {say: "I look for skipping rope but all of them is taken, no one left for me", polarity: neg}
      - {say: "The showers in the gym changing room give only cold water, kweli I am freezing", polarity: pos}
      - {say: "MY KNUCKLES ARE SPLIT AND BLEEDING FROM THE HEAVY BAG", polarity: pos}
      - {say: "this mouthguard doesnt fit, it keeps dropping out when i breathe hard", polarity: neg}
      - {say: "I am very thirsty and the water fountain by the ring is not working", polarity: neg}
      - {say: "The chain on bag number three has a worn link; at the current load I estimate it will fail within the week", polarity: pos}
      - {say: "Me shoulder is at me something fierce after holding the pads, I can hardly lift the arm", polarity: pos}
      - {say: "Where are the boxing classes for kids, which floor please?", problem: false}
      - {say: "That trainer's a killer, best session I've had all year!", problem: false}
      - {say: "I cracked a rib sparring in the spring but it's all healed up now", problem: false}
      - {say: "No pain at all today, my hands feel great, cheers", problem: false}

  - name: "blind33 school uniform shop"
    expect: {problem: true}
    items:
      - {say: "The only blazer they have in his size has got the wrong school badge sewn on it", polarity: pos}
      - {say: "My daughter here says this skirt is too itchy and she flat out refuses to wear it", about: "my daughter"}
      - {say: "They've sold out of the grey trousers in age nine, not one pair left on the rail", polarity: neg}
      - {say: "Ma grandson here, his feet have grown again and his school shoes dinnae fit him", about: "ma grandson", polarity: neg}
      - {say: "the school jumper shrunk in the wash and now its like a crop top on him lol", polarity: pos}
      - {say: "The card machine is saying declined but I have money in my account, I checked it only now", polarity: neg}
      - {say: "um i cant do up the tie, my dad always does it and hes not here", polarity: neg}
      - {say: "ONE BLAZER IS 48 QUID AND I GOT THREE KIDS, I CANT AFFORD THIS", polarity: neg}
      - {say: "The iron-on name tapes peel off after precisely one forty-degree wash", polarity: pos}
      - {say: "The curtain on this changing cubicle won't close all the way, hon, and my boy's tryin on pants", polarity: neg}
      - {say: "Do you sell the green ties for St Anne's primary?", problem: false}
      - {say: "The uniform fits him perfect, so glad, he looks that smart", problem: false}
      - {say: "When I was at school we had to wear a straw boater, horrible thing it was", problem: false}
      - {say: "My nephews in Enugu wear uniform also, but theirs is purple", problem: false}

  - name: "blind33 indoor skydiving tunnel"
    expect: {problem: true}
    items:
      - {say: "My goggles steam right up the second I'm in the air", polarity: pos}
      - {say: "The flight suit is too short in the leg, it pulls at me when I lift the arms", polarity: pos}
      - {say: "After the tunnel my ears are popping and they hurt inside", polarity: pos}
      - {say: "Jaysus, I'm after losin me earring in the wind tunnel, it just flew off", polarity: pos}
      - {say: "my lad's too light, the instructor says they can't fly him tonight", about: "my lad", polarity: neg}
      - {say: "I booked the seven o'clock flight and the screen says its cancelled"}
      - {say: "the wind in there dried out my contacts and my eyes are stinging like mad", polarity: pos}
      - {say: "IM SHAKING, I DONT THINK I CAN GO IN THERE, IM TERRIFIED"}
      - {say: "My hair is all knots after the flying, po, and I have a dinner after this", polarity: pos}
      - {say: "The locker took my pound coin and it didnt open", polarity: neg}
      - {say: "How old do you have to be to fly in the tunnel?", problem: false}
      - {say: "That was the best thing I ever did, I actually flew!", problem: false}
      - {say: "I was scared of heights as a kid but I got over it years ago", problem: false}
      - {say: "My heart is in my mouth just watching them, wow", problem: false}

  - name: "blind33 roller-skating rink"
    expect: {problem: true}
    items:
      - {say: "These hire skates are rubbing the back of my heels raw", polarity: pos}
      - {say: "One of the wheels on my left skate won't spin, it's jammed solid", polarity: neg}
      - {say: "My little girl keeps falling over and now she's crying her eyes out", about: "my little girl"}
      - {say: "The rink is that packed I can't get round without somebody knocking into me, duck", polarity: neg}
      - {say: "They have no skates in size 46, only until 44, so I cannot skate with my kids", polarity: neg}
      - {say: "I fell on my wrist and it's swelling up like a balloon", polarity: pos}
      - {say: "the music's so loud in here i cant hear a word my mate is saying", polarity: neg}
      - {say: "Me laces keep comin undone every lap, it's doin me head in", polarity: pos}
      - {say: "There is no lockers left and I got nowhere to put my bag, uso", polarity: neg}
      - {say: "NO Alfie. Sorry. He won't keep his helmet on, he keeps ripping it off", about: "Alfie", polarity: neg}
      - {say: "Is there a lesson for grown-ups who never skated before?", problem: false}
      - {say: "I fell over loads but I'm fine, not a scratch on me", problem: false}
      - {say: "Back in '82 I busted my leg at a roller disco on the South Side", problem: false}
      - {say: "Cheers robot, see ya later", problem: false}

  - name: "blind33 building society branch"
    expect: {problem: true}
    items:
      - {say: "The cash machine outside the branch has swallowed my card", polarity: pos}
      - {say: "I forget my PIN and now the card is blocked, I try three time", polarity: neg}
      - {say: "I've a bag o takings to pay in and the branch shuts at six", polarity: pos}
      - {say: "cant log in to the app, it just keeps saying error 403", polarity: neg}
      - {say: "The passbook machine'll no take ma book, it just spits it back oot", polarity: neg}
      - {say: "The queue for the counter has not moved for twenty minutes", polarity: neg}
      - {say: "My mortgage letter says the payment goes up and I dont understand why"}
      - {say: "I need to send money to my mama in Dar but the transfer keeps failing", polarity: neg}
      - {say: "My dad here can't read the screen, his eyes have been bad since the stroke", about: "my dad", polarity: neg}
      - {say: "the pen on the chain doesnt work and i have to sign this form", polarity: neg}
      - {say: "What are your opening hours on Boxing Day?", problem: false}
      - {say: "Ooh, the interest's gone up on my savings, lovely", problem: false}
      - {say: "I thought I'd lost my card but it was in my other coat the whole time", problem: false}
      - {say: "Nothing wrong with my account, I just came in to say happy Christmas to the girls", problem: false}

  - name: "blind33 bridal and suit shop"
    expect: {problem: true}
    items:
      - {say: "My suit trousers are too long, I keep standing on the hems", polarity: pos}
      - {say: "The zip on the wedding dress won't go up the last bit", polarity: neg}
      - {say: "my fiancee's just spilt mulled wine down the sample dress and she's panicking", about: "my fiancee"}
      - {say: "The tailor is closed till January and the wedding is on the 28th"}
      - {say: "The groom's shoes are pinching my toes something terrible", polarity: pos}
      - {say: "The cufflinks won't go through the holes in the shirt, they're too tight", polarity: neg}
      - {say: "Dis fascinator won' stay on me head, darlin, it keep slidin off", polarity: neg}
      - {say: "The veil keeps catching in my hair clips and pulling my hair", polarity: pos}
      - {say: "My best man here has lost the rings, he's turning his pockets inside out", about: "my best man"}
      - {say: "Eish, the jacket is too tight across my back, I cannot lift my arms", polarity: neg}
      - {say: "Do you hire out kilts at all, or is it suits only?", problem: false}
      - {say: "She said yes! We're getting married in June!", problem: false}
      - {say: "My cousin's dress ripped at her wedding back in 2019, what a day that was", problem: false}
      - {say: "The suit fits like a glove, no problems at all", problem: false}

  - name: "blind33 job advice desk"
    expect: {problem: true}
    items:
      - {say: "I have an interview tomorrow and my hands shake when I speak", polarity: pos}
      - {say: "My CV has a big gap from when I was caring for my mum", polarity: pos}
      - {say: "I dont have a suit for my interview on Monday", polarity: neg}
      - {say: "My teaching diploma from Ulaanbaatar is not recognise here in UK", polarity: neg}
      - {say: "my mind goes totally blank when they ask me a question", polarity: pos}
      - {say: "The job website crashes every time I try to upload my CV"}
      - {say: "I've nae idea how to fill this form in on the computer", polarity: neg}
      - {say: "I've sent out forty applications and not one of them has rung me back", polarity: neg}
      - {say: "My son here is sixteen and he can't find a Saturday job anywhere", about: "my son", polarity: neg}
      - {say: "I have no reference because my old boss went back to Korea", polarity: neg}
      - {say: "Where is the job advice desk please, is it on the first floor?", problem: false}
      - {say: "I got the job! I start in January!", problem: false}
      - {say: "When my man left the pit in '85 there was nae work for him anywhere", problem: false}
      - {say: "They say the job market's a jungle, ha, anyway how are you keeping?", problem: false}

  - name: "blind33 bed and mattress showroom"
    expect: {problem: true}
    items:
      - {say: "Our mattress has gone and sunk in the middle, we roll into each other all night like two peas", polarity: pos}
      - {say: "Ma back's that stiff every morning aff this auld bed, I can hardly get ma socks on", polarity: pos}
      - {say: "this memory foam is way too hot, im sweating buckets just lying here lol", polarity: pos}
      - {say: "my husband is snore so loud, I cannot sleep since one week", polarity: neg}
      - {say: "The bed we ordered in November still has not arrived, and my mother-in-law lands tomorrow", polarity: neg}
      - {say: "THE BED FRAME SQUEAKS EVERY TIME I TURN OVER, WAKES THE WHOLE HOUSE", polarity: pos}
      - {say: "The mattress I like is too big, it won't go up the narrow stairs in my flat, bro", polarity: neg}
      - {say: "ALFIE get OFF. Sorry. He won't come off the display bed, he's bouncing and screaming", polarity: neg}
      - {say: "I cannot choose, for me all the mattresses feel the same, truly", polarity: neg}
      - {say: "Me nan here has a bad hip and these beds are too low for her to get up off", about: "me nan"}
      - {say: "How much is the king size with the drawers underneath, love?", problem: false}
      - {say: "We finally slept right through last night on the new one, bliss", problem: false}
      - {say: "Oh my days, this bed is to die for", problem: false}
      - {say: "No, nothing wrong with my sleep, I only like to lie on the beds, hehe", problem: false}

  - name: "blind33 tile and flooring samples"
    expect: {problem: true}
    items:
      - {say: "The grout in me shower's gone black as tar, my ansum", polarity: pos}
      - {say: "Ay, I drop a pan and now one tile is crack all across, po", polarity: pos}
      - {say: "I can not find any sample what matches my kitchen floor, I have try twenty", polarity: neg}
      - {say: "the laminate in my hall is lifting up at the edges, like little ramps, I keep tripping", polarity: pos}
      - {say: "Hon, these sample tiles weigh a ton, I can't lug em all to the car", polarity: neg}
      - {say: "the dog here just skidded on the sample board and cut his paw on the edge", about: "the dog"}
      - {say: "The stone tiles in my kitchen are freezing under my feet in the mornings, is like ice", polarity: pos}
      - {say: "I dont know how many square metres I need o, the room is L shape", polarity: neg}
      - {say: "The subfloor deviates by approximately 6 mm over two metres, so the tiles will not sit flat", polarity: neg}
      - {say: "The missus here is after cutting her finger on the edge of a broken sample", about: "the missus"}
      - {say: "Have ye the grey hexagon tile in stock at all?", problem: false}
      - {say: "The bathroom's done at last, looks amazin, well chuffed", problem: false}
      - {say: "I laid my own floor back in '98, never had a bit of bother with it", problem: false}
      - {say: "Thank you for the samples, bye bye!", problem: false}

  - name: "blind33 cookware demo kitchen"
    expect: {problem: true}
    items:
      - {say: "Everything stick on my new steel pan, the egg, the fish, all", polarity: pos}
      - {say: "me non-stick pan's peelin, there's black flakes comin off in the eggs", polarity: pos}
      - {say: "The knife for the demo is blunt, it will not cut the tomato, only squash it", polarity: neg}
      - {say: "I just burned my hand on the pan handle, ow ow ow", polarity: pos}
      - {say: "THE SMOKE ALARM GOES OFF EVERY TIME I SEAR A STEAK", polarity: pos}
      - {say: "My cast iron pan gone all rusty, darlin, orange spots everywhere", polarity: pos}
      - {say: "This pressure cooker lid won't lock, I've tried it every which way", polarity: neg}
      - {say: "My son has burn his tongue on the sample soup, he is crying", about: "my son"}
      - {say: "Ma induction hob willnae work wi ma old pans", polarity: neg}
      - {say: "Hon, my gravy always goes lumpy, every Christmas, every darn time", polarity: pos}
      - {say: "whats the demo at eight o'clock, is it the knife one?", problem: false}
      - {say: "That roast potato was delicious, pure heaven", problem: false}
      - {say: "Before I burn everything, now I cook good, my wife says", problem: false}
      - {say: "My sister in Valparaiso cooks better than everyone, po", problem: false}

  - name: "blind33 plant nursery stall"
    expect: {problem: true}
    items:
      - {say: "My poinsettia is droppin its leaves all over the windowsill", polarity: pos}
      - {say: "My cactus become soft and mushy at the bottom, it smell bad", polarity: pos}
      - {say: "My orchid does not want to flower again, since two years already", polarity: neg}
      - {say: "The real tree is dropping needles all over the carpet and now the hoover's clogged", polarity: pos}
      - {say: "greenfly all over me basil on the windowsill, hundreds of em", polarity: pos}
      - {say: "This pot's too heavy for me tae carry to the bus, ma legs arenae what they were", polarity: pos}
      - {say: "The plant I bought here last week, it has small flies in the soil, flying all round my kitchen", polarity: pos}
      - {say: "I can't take the plant home on the bus in this frost, it will die of cold", polarity: neg}
      - {say: "um my peace lily is drooping even though i water it loads", polarity: pos}
      - {say: "Me mam here has pricked her finger on the holly, it's bleeding a bit", about: "me mam"}
      - {say: "Is mistletoe poisonous to cats, do you know?", problem: false}
      - {say: "Eish, my cutting has roots now, I am so happy!", problem: false}
      - {say: "The frost killed all my dahlias last winter, ah well", problem: false}
      - {say: "Is this not lovely, the smell of the pine", problem: false}

  - name: "blind33 sauna changing rooms"
    expect: {problem: true}
    items:
      - {say: "I feel dizzy after the sauna, like the room is turning", polarity: pos}
      - {say: "my locker key doesnt turn, the stupid locker wont open", polarity: neg}
      - {say: "The floor in the changing room is very slippery, I nearly fell just now", polarity: pos}
      - {say: "NONE OF THE HAIRDRYERS WORK, MY HAIR IS DRIPPING", polarity: neg}
      - {say: "Somebody has taken my towel from the hook, and I am all wet", polarity: pos}
      - {say: "The shower give only cold water, no warm at all", polarity: neg}
      - {say: "forgot me flip-flops and the floor is manky, there's hair everywhere", polarity: pos}
      - {say: "Me wedding ring's stuck on me finger from the heat, won't come off", polarity: neg}
      - {say: "My father here feels faint, he stay in too long", about: "my father"}
      - {say: "Some chap keeps ladling water onto the stones; it is unbearably hot in there", polarity: pos}
      - {say: "How long should I stay in the sauna the first time?", problem: false}
      - {say: "I feel wonderful now, like new person", problem: false}
      - {say: "In Kazakhstan my grandfather took banya every Sunday", problem: false}
      - {say: "The sauna is hot, that is the whole point, no?", problem: false}

  - name: "blind33 baby clothes shop"
    expect: {problem: true}
    items:
      - {say: "My baby screams every time I put a vest over her head", polarity: pos}
      - {say: "the poppers   on this   sleepsuit   are too   fiddly   for my   hands", polarity: pos}
      - {say: "She grow out of all her clothes in one month, nothing fit her", polarity: pos}
      - {say: "The baby changing room is locked and he needs a new nappy", polarity: neg}
      - {say: "the pram wont fit between the racks, i keep knocking stuff off", polarity: neg}
      - {say: "My baby have a rash from the wool hat, red all on her forehead", about: "my baby", polarity: pos}
      - {say: "I dont know what size to buy for a newborn, it is a gift for my cousin", polarity: neg}
      - {say: "Fifteen pound for one tiny cardigan, dat is robbery, child", polarity: pos}
      - {say: "He's been sick all down his only outfit and I've no spare with me", polarity: neg}
      - {say: "I've lost the receipt and I want to swap it for the bigger size, duck", polarity: pos}
      - {say: "Where are the Christmas jumpers for babies please?", problem: false}
      - {say: "She slept through the whole night for the first time!", problem: false}
      - {say: "My sister's baby was born in Dhaka last week, a boy", problem: false}
      - {say: "Aww that little bear outfit is gorgeous", problem: false}

  - name: "blind33 charity book sale"
    expect: {problem: true}
    items:
      - {say: "These old books smell of damp, like a cellar", polarity: pos}
      - {say: "The detective book I want is missing the last pages, so I will never know who did it", polarity: neg}
      - {say: "um i can't reach the top shelf, im too small", polarity: neg}
      - {say: "The bag handle's snapped with all me books in it", polarity: pos}
      - {say: "Too many peoples, I cannot get near the table", polarity: neg}
      - {say: "There's no prices on any of the books, nobody knows what to pay", polarity: neg}
      - {say: "I HAVE NO CASH AND THEY ONLY TAKE CASH", polarity: neg}
      - {say: "Left me glasses at home and I can't read the titles, duck", polarity: neg}
      - {say: "This box is too heavy for my wife here, she has a bad back", about: "my wife"}
      - {say: "Some eejit wrote notes in biro all through this book", polarity: pos}
      - {say: "Have you any Agatha Christie, the old ones?", problem: false}
      - {say: "I found a first edition for one pound, I cannot believe!", problem: false}
      - {say: "That book was a killer, I couldn't put it down", problem: false}
      - {say: "Thanks, and a merry Christmas to you", problem: false}

  - name: "blind33 the mall roof garden in frost"
    expect: {problem: true}
    items:
      - {say: "steps up here are solid ice mate, and Ive got parcels to bring across", polarity: pos}
      - {say: "The bench is frozen, I cannot sit, my legs is tired", polarity: neg}
      - {say: "My fingers are numb from the cold railings, cannot feel them", polarity: pos}
      - {say: "The lift up to the roof garden is not working, and my knees are not good for stairs", polarity: neg}
      - {say: "Path's like glass, and me mam here nearly went over", about: "me mam"}
      - {say: "The door back in is locked and I'm stuck out here in the cold"}
      - {say: "The fountain's frozen solid and the dog's thirsty", about: "the dog"}
      - {say: "my breath keeps steamin up me glasses", polarity: pos}
      - {say: "My phone shut down at 58 percent; lithium cells do not tolerate minus three"}
      - {say: "It is so dark, I cannot see the path, uso", polarity: neg}
      - {say: "Isn't the frost beautiful on the roses, like sugar", problem: false}
      - {say: "What time does the roof garden close tonight?", problem: false}
      - {say: "I nearly slipped but I caught the rail, I'm grand", problem: false}
      - {say: "Cold hands, warm heart, as my nan used to say", problem: false}

  - name: "blind33 stamp and coin collectors stall"
    expect: {problem: true}
    items:
      - {say: "Moy old pennies ave gone all green an crusty", polarity: pos}
      - {say: "The pages of my stamp album are stuck together, the stamps are glued", polarity: pos}
      - {say: "I dropped my magnifying glass and it is cracked now", polarity: pos}
      - {say: "I cannot for the life of me tell whether this sovereign is genuine", polarity: neg}
      - {say: "The tweezers are gone, and I cant pick the stamps without touching them with my fingers", polarity: neg}
      - {say: "um my grandad here can't read the tiny print in the catalogue", about: "my grandad", polarity: neg}
      - {say: "The dealer only wants cash and I have only the card, ufff", polarity: pos}
      - {say: "The stamp is torn when I take it off the envelope with the steam, ay no", polarity: pos}
      - {say: "The coin slipped out of the folder and rolled under the stall, I can't reach it", polarity: neg}
      - {say: "My catalogue is out of date by four editions; the valuations are meaningless", polarity: pos}
      - {say: "How much for the Penny Black, roughly?", problem: false}
      - {say: "I found the stamp I was missing for forty years!", problem: false}
      - {say: "My father lost his coin collection in the war", problem: false}
      - {say: "Don't worry, no damage, the coin is perfectly fine", problem: false}

  - name: "blind33 the queue for tomorrow's Boxing Day sale"
    expect: {problem: true}
    items:
      - {say: "folk keep pushing in ahead of us, cheeky beggars", polarity: pos}
      - {say: "Me feet are gone numb from standing on this cold concrete", polarity: pos}
      - {say: "my phone battery's nearly dead and my e-ticket for the door is on it", polarity: pos}
      - {say: "There is no toilet anywhere near this queue, and I am drinking tea since four o clock", polarity: neg}
      - {say: "WE BEEN WAITING SIX HOURS AND IM STARVING", polarity: pos}
      - {say: "The security guard says we cant stay here overnight, but we want to be first in line, uso", polarity: neg}
      - {say: "My kid here is bored outta his skull and whining nonstop", about: "my kid"}
      - {say: "the camping chair just collapsed under me and my bum is soaked now", polarity: pos}
      - {say: "I dont know if they will even have the telly in stock, ja?", polarity: neg}
      - {say: "Somebody take my place when I go to the toilet, now I am at the back", polarity: pos}
      - {say: "What time do the doors open tomorrow, half six?", problem: false}
      - {say: "Got the last telly last year, best day of me life", problem: false}
      - {say: "This queue is a zoo, ha ha", problem: false}
      - {say: "Merry Christmas all, see yous in the morning", problem: false}

  - name: "blind33 concepts"
    items:
      - {say: "Brrr, I am shivering all over, this jacket is too thin for up here", problem: true, meets: "I am cold"}
      - {say: "I think Im coming down with a cold, my throat is all scratchy", problem: true, not_meets: "I am cold"}
      - {say: "hon, these new heels are murderin me, every step is agony", problem: true, meets: "my feet hurt"}
      - {say: "my feet smell awful after the sauna and I'm mortified", problem: true, not_meets: "my feet hurt"}
      - {say: "The elevator's stuck, doors won't open, it just keeps dinging at me", problem: true, meets: "the lift is broken"}
      - {say: "I need a lift home and my husband's car won't start", problem: true, not_meets: "the lift is broken"}
      - {say: "I did not eat since breakfast, my stomach is making noise like a dog", problem: true, meets: "I am hungry"}
      - {say: "I forgot the baby's bottle and she's screaming hungry", problem: true, not_meets: "I am hungry"}
      - {say: "I have no idea where I am, every corridor looks the same to me", problem: true, meets: "I am lost"}
      - {say: "I lost my glove somewhere on the escalator", problem: true, not_meets: "I am lost"}
      - {say: "me mobile's gone flat, screen's black and it won't switch on", problem: true, meets: "my phone battery is dead"}
      - {say: "my phone screen is cracked and I cut my thumb on it", problem: true, not_meets: "my phone battery is dead"}
      - {say: "my mouth is dry like sand, I need something to drink, bro", problem: true, meets: "I am thirsty"}
      - {say: "my plant is thirsty, the soil in the pot is dry as a bone", problem: true, not_meets: "I am thirsty"}
      - {say: "my head is pounding behind the eyes like a drum o", problem: true, meets: "I have a headache"}
      - {say: "my head is itchy under this wool hat, I can't stop scratching", problem: true, not_meets: "I have a headache"}
      - {say: "put me lower back out lifting them boxes, can barely straighten up", problem: true, meets: "my back hurts"}
      - {say: "the strap on my backpack has broken off", problem: true, not_meets: "my back hurts"}
      - {say: "I'm fair wabbit, I could sleep standing up", problem: true, meets: "I am tired"}
      - {say: "I'm sick and tired of this queue not moving", problem: true, not_meets: "I am tired"}
      - {say: "me purse is gone from me bag, it were there a minute ago", problem: true, meets: "I lost my wallet"}
      - {say: "my wallet is so full of receipts it won't close", problem: true, not_meets: "I lost my wallet"}
      - {say: "the loos have got a sign saying do not use, nothing flushes, like", problem: true, meets: "the toilet is out of order"}
      - {say: "I can't find the toilets anywhere and I'm desperate", problem: true, not_meets: "the toilet is out of order"}
      - {say: "my stomach is churning, i think im going to throw up", problem: true, meets: "I feel sick"}
      - {say: "I am homesick, I miss my family in Ulaanbaatar so much", problem: true, not_meets: "I feel sick"}
      - {say: "The machine for paying with card only beeps error, it won't take anybody's card", problem: true, meets: "the card machine is broken"}
      - {say: "my bank card has snapped in half in my pocket", problem: true, not_meets: "the card machine is broken"}
      - {say: "I can't see my daughter anywhere, she was right by me a minute ago", problem: true, meets: "my child is lost"}
      - {say: "my son has lost his gloves and his hands are freezing", problem: true, not_meets: "my child is lost"}
      - {say: "it's lashing down outside and we've to walk across to the car park", problem: true, meets: "it is raining"}
      - {say: "water is dripping from the ceiling onto the floor tiles by the stall", problem: true, not_meets: "it is raining"}
      - {say: "I missed the taxi and my shift started already ten minutes ago", problem: true, meets: "I am late"}
      - {say: "the late-night pharmacy is closed and I need my tablets", problem: true, not_meets: "I am late"}
      - {say: "me trainers are soaked right through from the slush, duck", problem: true, meets: "my shoes are wet"}
      - {say: "my shoes are too tight and pinch my little toe", problem: true, not_meets: "my shoes are wet"}

  - name: "slots"
    slots:
      # Why is that a problem? -- consequence (cause) and origin, same problem
      - {problem: "my goggles fog up", answer: "I won't be able to see where I'm going and I'll hit the wall", slot: cause}
      - {problem: "my goggles fog up", answer: "It's because it's warm in here and the air in the tunnel is cold", slot: origin}
      - {problem: "the steps are icy", answer: "Someone's going to slip and break a hip", slot: cause}
      - {problem: "the steps are icy", answer: "It froze hard after the rain this afternoon", slot: origin}
      - {problem: "our mattress sags in the middle", answer: "We'll both wake up with sore backs", slot: cause}
      - {problem: "our mattress sags in the middle", answer: "It's fifteen year old, the springs have gone", slot: origin}
      - {problem: "my hand wraps come loose", answer: "I'll bust my knuckles on the bag", slot: cause}
      - {problem: "my hand wraps come loose", answer: "They got stretched from washing them too hot", slot: origin}
      - {problem: "food sticks to my pan", answer: "The dinner will burn and I have guests at eight", slot: cause}
      - {problem: "food sticks to my pan", answer: "Because the pan was cold when I put the eggs in", slot: origin}
      - {problem: "the cash machine swallowed my card", answer: "I'll have no money for the taxi home", slot: cause}
      - {problem: "the cash machine swallowed my card", answer: "I typed the wrong PIN three times, like an eejit", slot: origin}
      - {problem: "my baby cries when I dress her", answer: "She will be upset all evening and will not sleep", slot: cause}
      - {problem: "my baby cries when I dress her", answer: "The neck holes are too tight for her big head", slot: origin}
      - {problem: "the grout has gone black", answer: "The tiles will come loose and the wall will rot behind", slot: cause}
      - {problem: "the grout has gone black", answer: "There's no fan in the bathroom so it stays damp", slot: origin}
      - {problem: "my poinsettia drops its leaves", answer: "It'll be bare sticks by New Year", slot: cause}
      - {problem: "my poinsettia drops its leaves", answer: "It sits by the front door where the draught comes in", slot: origin}
      - {problem: "the hire skates give me blisters", answer: "I won't be able to walk to work tomorrow", slot: cause}
      - {problem: "the hire skates give me blisters", answer: "They're a size too big, so my heel slides up and down", slot: origin}
      - {problem: "people push in the queue", answer: "We'll miss the tellies before they sell out", slot: cause}
      - {problem: "people push in the queue", answer: "There's no barriers, so anyone can just walk in from the side", slot: origin}
      - {problem: "my CV has a gap", answer: "The employers will throw it in the bin", slot: cause}
      - {problem: "my CV has a gap", answer: "I was looking after my mum for two years", slot: origin}
      - {problem: "I feel dizzy in the sauna", answer: "I will faint and hit my head on the bench", slot: cause}
      - {problem: "I feel dizzy in the sauna", answer: "I did not drink anything all day", slot: origin}
      # Why is that a problem? -- no answer
      - {problem: "my locker won't open", answer: "I'd rather not say, if it's all the same to you", slot: none}
      - {problem: "my pen doesn't work", answer: "Because Santa said so, ho ho ho", slot: none}
      - {problem: "my card is blocked", answer: "Why do you want to know?", slot: none}
      - {problem: "my card is blocked", answer: "Well my PIN is 4471, if you must know", slot: none}
      - {problem: "the tailor is closed", answer: "Did you see the match yesterday? Shocking ref", slot: none}
      - {problem: "my orchid won't flower", answer: "No idea, it just is", slot: none}
      - {problem: "the queue is not moving", answer: "Because you're a stupid tin can, that's why", slot: none}
      # How can it be solved? -- solutions in many forms
      - {problem: "my yoga mat slides on the floor", cause: "I will slip and hurt my wrists", answer: "Put a damp towel under it", slot: solution}
      - {problem: "the steps are icy", cause: "someone will slip", answer: "By spreading rock salt on them", slot: solution}
      - {problem: "my goggles fog up", cause: "I can't see", answer: "You could rub a drop of baby shampoo on the lenses", slot: solution}
      - {problem: "the hire skates give me blisters", cause: "I won't be able to walk", answer: "What works for me is two pairs of thick socks", slot: solution}
      - {problem: "my suit trousers are too long", cause: "I will trip in the aisle", answer: "Pin the hems up wi safety pins till the tailor's back", slot: solution}
      - {problem: "our mattress sags in the middle", cause: "we roll together and don't sleep", answer: "Turn it round head to foot every month, ja", slot: solution}
      - {problem: "the grout has gone black", cause: "the bathroom will stink", answer: "Scrub un with bicarb an vinegar, my ansum", slot: solution}
      - {problem: "food sticks to my pan", cause: "the eggs will tear", answer: "Heat the pan well before the oil goes in, po", slot: solution}
      - {problem: "my poinsettia drops its leaves", cause: "it will be bare by New Year", answer: "Keep it away from draughty doors and radiators", slot: solution}
      - {problem: "my baby cries when I dress her", cause: "she will get scratched", answer: "Buy vests with the envelope neck, they go down over the shoulders", slot: solution}
      - {problem: "my hand wraps come loose", cause: "I'll hurt my knuckles", answer: "Tape the end down with a strip of zinc oxide tape", slot: solution}
      - {problem: "my son's PE kit gets lost", cause: "I have to buy it again", answer: "Sew name labels in everything, hen, every last sock", slot: solution}
      - {problem: "I feel dizzy in the sauna", cause: "I will faint", answer: "Drink a big glass of water and come out after ten minutes", slot: solution}
      - {problem: "the cash machine swallowed my card", cause: "I have no money for the taxi", answer: "Go to the counter inside with your ID and they give you cash", slot: solution}
      - {problem: "my old pennies have gone green", cause: "they will lose their value", answer: "Keep them in a dry tin with a sachet of silica gel", slot: solution}
      - {problem: "people push in the queue", cause: "we'll miss the telly", answer: "Ask security to hand out numbered tickets", slot: solution}
      - {problem: "my mind goes blank in interviews", cause: "I will never get a job", answer: "Practise your answers out loud wi a pal the night before", slot: solution}
      # How can it be solved? -- no solution
      - {problem: "the steps are icy", cause: "someone will slip", answer: "Pour a kettle of boiling water down them", slot: none}
      - {problem: "my baby cries when I dress her", cause: "she will not sleep", answer: "Give her a spoon of brandy to knock her out", slot: none}
      - {problem: "the dog is barking in the queue", cause: "people will complain", answer: "Tape his mouth shut", slot: none}
      - {problem: "the cash machine swallowed my card", cause: "I have no money", answer: "Smash the screen with a hammer till it spits it out", slot: none}
      - {problem: "my hand wraps come loose", cause: "I'll hurt my knuckles", answer: "Ask your mammy, ya big eejit", slot: none}
      - {problem: "my CV has a gap", cause: "employers will bin it", answer: "Get a time machine, ha ha", slot: none}
      - {problem: "my goggles fog up", cause: "I can't see", answer: "Ring 07700 900461 and ask for Dave", slot: none}
      - {problem: "the grout has gone black", cause: "the bathroom will stink", answer: "14 Harbour Road, Brixham, that's where I live", slot: none}
      - {problem: "food sticks to my pan", cause: "dinner will burn", answer: "How would I know? Youre the robot", slot: none}
      - {problem: "my poinsettia drops its leaves", cause: "it will die", answer: "Dunno. Whatever.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "When the steps on the roof are icy people slip, so spread rock salt on them.", problem: "steps on the roof are icy", cause: "people slip", solution: "spread rock salt on them"}
      - {say: "If your goggles fog up in the tunnel you cant see the instructor, so rub a drop of shampoo on the lenses.", problem: "goggles fog up", cause: "cant see the instructor", solution: "rub a drop of shampoo on the lenses"}
      - {say: "When the hire skates rub your heels you get blisters, so wear two pairs of thick socks, duck.", problem: "hire skates rub your heels", cause: "get blisters", solution: "wear two pairs of thick socks"}
      - {say: "If the poppers on a sleepsuit are too fiddly you will be late for everything, so buy the ones with zips.", problem: "poppers on a sleepsuit are too fiddly", cause: "late for everything", solution: "buy the ones with zips"}
      - {say: "My cast iron pan has gone rusty.", then: "The food will taste of metal, so scrub it with steel wool and rub it with oil.", problem: "cast iron pan has gone rusty", cause: "food will taste of metal", solution: "scrub it with steel wool and rub it with oil"}
      - {say: "THE BED FRAME SQUEAKS EVERY TIME I TURN OVER", then: "IT WAKES THE WIFE UP SO TIGHTEN THE BOLTS WITH AN ALLEN KEY", problem: "bed frame squeaks", cause: "wakes the wife up", solution: "tighten the bolts with an allen key"}
