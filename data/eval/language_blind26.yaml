# Language evaluation set "blind26".
# Written 2026-12-25, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicons, tests, other evaluation
# sets, READMEs or git history of the project were read, and the system was not run.
# Every utterance was written by hand, as people talk, not from any word list.
#
# Settings: bagel bakery, cookware and knife shop, phone-case and screen-protector kiosk,
#   juggling and circus-skills workshop, giant chess corner, calligraphy and engraving stall,
#   Christmas tree sellers in the car park, wreath-making workshop, ice sculpture display,
#   gift exchange desk on Christmas evening, electric bike hire, model kit and hobby shop,
#   fish and chip counter, tea and coffee merchant, spice stall, massage chairs, hat shop,
#   sock and slipper stall, mattress try-out corner.
# Speakers: Bulgarian, Albanian, Zimbabwean, Trinidadian, Chilean, Peruvian, Cuban, Indonesian,
#   Malaysian and Norwegian speakers or learners of English, an Aberdonian, a Liverpudlian,
#   a Midwesterner from Minnesota, a Californian surfer, a man with a stutter, a chef on a break,
#   a woman on crutches, a nervous teenager on a first date, a grandfather who keeps losing
#   his thread. Mixed in: typos, missing apostrophes, text speak, hedges, rambling, politeness,
#   sarcasm, companions' troubles, two troubles in one sentence, Christmas Day evening mood.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with
#                    them, here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words, negated trouble ("nothing wrong"), facts nobody is troubled
#                    by, thanks and goodbyes.
#   about:     whose problem it is, as said (only when it is not the speaker's).
#   polarity:  neg = the trouble is a negated or failed state (won't, can't, isn't working),
#              pos otherwise; only where clear.
#   meets:     a plain concept the utterance's problem is an instance of (said plainly, e.g.
#              "I am cold", "my feet hurt", "the lift is broken"); not_meets = a near miss it
#              must not be taken for.
#   slots:     answer to "Why is that a problem?" (no cause given): cause = consequence,
#              origin = where it came from, none = refusal/joke/insult/private info/unrelated/
#              dunno/question. With a cause given, the answer to "How can it be solved?":
#              solution = a fix, none = as above (and harmful "fixes").
#   lessons:   one sentence (or two turns with `then`) teaching a whole problem/cause/solution.
sections:
  # 1. bagel bakery; a Bulgarian learner of English, and others in the queue
  - name: "blind26 bagel bakery"
    expect: {problem: true}
    items:
      - {say: "Excuse me, the bagel you sell me is still frozen in the middle, like ice.", polarity: pos}
      - {say: "Sorry, my English is not so good... the toaster on the counter is not working, I press and nothing.", polarity: neg}
      - {say: "I have allergy to sesame and every bagel here is covered in seeds, I am little bit worried.", polarity: pos}
      - {say: "My son, he drop his bagel on the floor and now he is crying and crying.", about: "my son"}
      - {say: "The queue is so long and my parking ticket runs out in ten minutes."}
      - {say: "cant find any napkins anywhere and ive got cream cheese all over my fingers", polarity: pos}
      - {say: "The card machine won't take my card, it keeps saying declined.", polarity: neg}
      - {say: "Oh wonderful, just wonderful, the toaster's eaten my bagel and it's on fire.", polarity: pos}
      - {say: "What time do you start baking in the morning?", problem: false}
      - {say: "These everything bagels are honestly the best in town.", problem: false}
      - {say: "My grandmother used to burn the banitsa every Sunday back in Sofia, ha.", problem: false}
      - {say: "Oh no, they've given me an extra bagel for free, what a tragedy.", problem: false}

  # 2. cookware and knife shop; a chef on a break
  - name: "blind26 cookware and knife shop"
    expect: {problem: true}
    items:
      - {say: "I've just caught my thumb on the display knife and it's bleeding all over your nice box.", polarity: pos}
      - {say: "My whetstone's cracked right down the middle, so that's that.", polarity: pos}
      - {say: "The frying pan I bought here last week won't sit flat on my hob, it spins like a top.", polarity: neg}
      - {say: "Chef here, on me break — my back's in bits from standing at the pass since six.", polarity: pos}
      - {say: "The santoku I want is locked in the cabinet and there's nobody at the till to open it."}
      - {say: "My commis is with me and he's burnt his hand on the demo pan, look at it.", about: "my commis"}
      - {say: "I can't get the lid off this pressure cooker, it's completely jammed.", polarity: neg}
      - {say: "Honestly these tongs are rubbish, they don't grip anything, I've dropped three sausages.", polarity: neg}
      - {say: "Do you sell Japanese carbon steel or only stainless?", problem: false}
      - {say: "Killing it tonight, chef, that demo sauce was unreal.", problem: false}
      - {say: "Nah, nothing wrong, I'm just browsing till my break's over.", problem: false}
      - {say: "Cheers for holding the door, mate, merry Christmas.", problem: false}

  # 3. phone-case and screen-protector kiosk; an Indonesian learner of English
  - name: "blind26 phone-case kiosk"
    expect: {problem: true}
    items:
      - {say: "Sorry, my phone screen is cracked, I dropped it on the escalator just now.", polarity: pos}
      - {say: "The screen protector they put for me has bubbles everywhere, I cannot see properly.", polarity: pos}
      - {say: "My phone is not charging anymore since this morning, the cable is fine I think.", polarity: neg}
      - {say: "None of these cases fit my phone, it is too new model maybe.", polarity: neg}
      - {say: "my battery 2% and i need call my husband to pick me up, pls help", polarity: pos}
      - {say: "My little sister is with me and she lost one of her earphones somewhere here.", about: "my little sister"}
      - {say: "The touch screen doesnt respond at the bottom part so I can't type anything.", polarity: neg}
      - {say: "This case is so tight, I break my nail trying to take it off, aduh.", polarity: pos}
      - {say: "How much for the clear case with the glitter inside?", problem: false}
      - {say: "My friend in Jakarta broke her phone last year, so sad for her.", problem: false}
      - {say: "The new protector is perfect, thank you very much!", problem: false}
      - {say: "Phone screens are made from a special hardened glass.", problem: false}

  # 4. juggling and circus-skills workshop; a Trinidadian
  - name: "blind26 juggling workshop"
    expect: {problem: true}
    items:
      - {say: "Boy, I keep dropping the clubs on meh foot and it hurtin' now.", polarity: pos}
      - {say: "The unicycle seat too high, I cyah reach the pedals at all."}
      - {say: "Meh arms tired tired, I been throwing these balls for a hour straight.", polarity: pos}
      - {say: "One of the juggling balls split open and the rice spillin' out all over the mat.", polarity: pos}
      - {say: "Mih cousin here with me and he get the diabolo string tangle up round he wrist.", about: "mih cousin"}
      - {say: "It too hot in this tent, I sweatin' like I in Port of Spain in August.", polarity: pos}
      - {say: "I lose the instruction sheet and now I doh remember the next trick."}
      - {say: "The spinning plate won't stay up on the stick, it keep fallin' off.", polarity: neg}
      - {say: "Wha' time the fire show does start?", problem: false}
      - {say: "Eh, break a leg in the show tonight, allyuh!", problem: false}
      - {say: "Last Carnival I sprain meh ankle on the stilts, but that done and gone long time.", problem: false}
      - {say: "Nah man, I good, nothing hurting me.", problem: false}

  # 5. giant chess corner; a grandfather who keeps losing his thread
  - name: "blind26 giant chess corner"
    expect: {problem: true}
    items:
      - {say: "This king's far too heavy for my bad shoulder, I can barely... where was I? Yes, I can't lift it."}
      - {say: "My grandson's here with me, he's pinched his finger under the rook, now what was I saying.", about: "my grandson"}
      - {say: "My knees are aching from standing, it was the same in the army, we stood for hours, anyway, my knees.", polarity: pos}
      - {say: "Somebody's walked off with the black queen and we can't finish the game.", polarity: pos}
      - {say: "I've lost my reading glasses, I had them when I, hmm, when I came in, I'm fairly sure.", polarity: pos}
      - {say: "The sun's coming through that skylight right into my eyes and I can't see the board."}
      - {say: "There's no bench anywhere and I need to sit down, I'm feeling ever so wobbly."}
      - {say: "My hearing aid's stopped working, I can't hear the young fellow calling his moves.", polarity: neg}
      - {say: "Do you play chess yourself, young robot?", problem: false}
      - {say: "Checkmate! Ha, I've still got it, at eighty-three.", problem: false}
      - {say: "My brother Alfie, God rest him, used to get terrible headaches at the chess club in fifty-two.", problem: false}
      - {say: "I'm in a spot of bother now, my bishop's trapped, ha ha, he's done for.", problem: false}

  # 6. calligraphy and engraving stall; a Malaysian speaker
  - name: "blind26 calligraphy and engraving stall"
    expect: {problem: true}
    items:
      - {say: "Aiyo, the ink spilled all over my sleeve already, white shirt some more.", polarity: pos}
      - {say: "The uncle engraved my mother's name wrong on the bracelet lah, it's for tonight.", polarity: pos}
      - {say: "My pen nib bent already, cannot write properly."}
      - {say: "I wait one hour for my engraving and still not ready, and my bus leaving soon."}
      - {say: "My hand shaking from the cold, all my letters come out crooked.", polarity: pos}
      - {say: "This pen doesn't write, the ink won't come out at all.", polarity: neg}
      - {say: "My friend with me got ink splash in her eye, she keep rubbing it.", about: "my friend"}
      - {say: "Cannot read the price tag, the writing too fancy haha, and nobody here to ask."}
      - {say: "Can you engrave Chinese characters on the back of a watch?", problem: false}
      - {say: "Wah, your brush lettering damn beautiful, how long you practise?", problem: false}
      - {say: "Last time my father's fountain pen leaked in his shirt pocket, long time ago already.", problem: false}
      - {say: "Okay, good night and merry Christmas ya!", problem: false}

  # 7. Christmas tree sellers in the car park; an Aberdonian
  - name: "blind26 Christmas tree sellers"
    expect: {problem: true}
    items:
      - {say: "Ah'm fair frozen stannin oot here waitin on a tree.", polarity: pos}
      - {say: "The tree'll nae fit in ma car, it's ower big by a mile.", polarity: neg}
      - {say: "My bairn's greetin, she's got pine needles stuck aa ower her mittens.", about: "my bairn"}
      - {say: "The nettin machine's jammed and there's a queue a mile lang ahint me.", polarity: pos}
      - {say: "Ma hands are aa sticky wi the resin and ah canna get it aff.", polarity: pos}
      - {say: "Ah've lost ma car keys somewhere in aa this mud.", polarity: pos}
      - {say: "The grun's that slippy wi ice, ah near went ower twice.", polarity: pos}
      - {say: "The card reader's nae workin and ah've nae cash on me at aa.", polarity: neg}
      - {say: "Fit like, robot? Fair busy the nicht, eh.", problem: false}
      - {say: "Fit time are ye shuttin up the lot the nicht?", problem: false}
      - {say: "Last year oor tree dropped aa its needles by Boxing Day, mind, but that's by wi.", problem: false}
      - {say: "Ah thocht ah'd left ma wallet at hame but it's here in ma jaicket aa the time.", problem: false}

  # 8. wreath-making workshop; a Norwegian speaker
  - name: "blind26 wreath-making workshop"
    expect: {problem: true}
    items:
      - {say: "The hot glue gun is not heating up, it is just cold.", polarity: neg}
      - {say: "I burned my finger on the glue, it hurts quite a lot actually.", polarity: pos}
      - {say: "My wreath keeps falling apart, the wire is not holding the branches."}
      - {say: "I have run out of pine cones and there are none left on the table.", polarity: pos}
      - {say: "My daughter here is allergic to something in these flowers, her eyes are all red.", about: "my daughter"}
      - {say: "The scissors are so blunt, I have been trying to cut this ribbon for five minutes.", polarity: pos}
      - {say: "It is a bit embarrassing, but I think I have glued my sleeve to the table.", polarity: pos}
      - {say: "There is not enough light at this table, I can hardly see what I am doing and my eyes are tired."}
      - {say: "How long is the workshop, and may I take the wreath home after?", problem: false}
      - {say: "In Norway we hang these on the door too, it is a tradition.", problem: false}
      - {say: "Tusen takk, this was really koselig, a very nice evening.", problem: false}
      - {say: "No, no, nothing is wrong, I am just slow with my hands.", problem: false}

  # 9. ice sculpture display; a nervous teenager on a first date
  - name: "blind26 ice sculpture display"
    expect: {problem: true}
    items:
      - {say: "um so my date's like really cold and she didn't bring a coat?", about: "my date"}
      - {say: "I, uh, slipped by the ice swan and now my jeans are soaked, great.", polarity: pos}
      - {say: "my phone died so I can't take a pic of us with the reindeer, which was like the whole plan", polarity: pos}
      - {say: "sorry, um, my hands are literally shaking and I can't make it stop", polarity: pos}
      - {say: "she wants a hot chocolate and I think I left my wallet on the bus, oh no oh no", polarity: pos}
      - {say: "the lights inside the ice dragon stopped working right when we got here", polarity: neg}
      - {say: "I think I'm gonna be sick, I ate three churros really fast to look cool", polarity: pos}
      - {say: "we can't see anything, there's a massive crowd right in front of us", polarity: neg}
      - {say: "is it, uh, real ice or like, plastic?", problem: false}
      - {say: "this is going really well actually, she laughed at my joke!", problem: false}
      - {say: "my mate Dan had a total nightmare on his first date last summer lol", problem: false}
      - {say: "nothing's wrong, I'm just, um, excited, I guess", problem: false}

  # 10. gift exchange desk on Christmas evening; a Liverpudlian
  - name: "blind26 gift exchange desk"
    expect: {problem: true}
    items:
      - {say: "Me mam got me a jumper two sizes too small an' I've lost the receipt, like.", polarity: pos}
      - {say: "The desk's meant to be open till eight an' there's no one on it, la.", polarity: pos}
      - {say: "Me nan's here with me an' she's been stood in this queue an hour, her legs are gone.", about: "me nan"}
      - {say: "This gift card won't scan, it keeps sayin' invalid.", polarity: neg}
      - {say: "Oh brilliant, just what I wanted on Christmas night, a toaster that won't even switch on.", polarity: neg}
      - {say: "I've got two of the same game an' they won't swap it without the box."}
      - {say: "Me lad's with me an' he's sobbin' his heart out 'cause his new drone's broke already.", about: "me lad"}
      - {say: "Everythin's shut an' I need batteries for the kids' toys an' me phone's on one percent, I'm proper stuck."}
      - {say: "Merry Christmas, robot, you look boss with that tinsel on ya.", problem: false}
      - {say: "Can ya swap somethin' without a receipt, d'ya know?", problem: false}
      - {say: "Our kid had his present robbed off the bus last Christmas, but he got it back in the end.", problem: false}
      - {say: "Ta-ra, la, see ya.", problem: false}

  # 11. electric bike hire; a Californian surfer
  - name: "blind26 electric bike hire"
    expect: {problem: true}
    items:
      - {say: "Dude, the battery on this e-bike is totally dead, like zero bars.", polarity: pos}
      - {say: "Oh awesome, love that, the app won't unlock the bike, it's just spinning, bro.", polarity: neg}
      - {say: "Bro, my helmet's way too tight, it's squishing my whole head.", polarity: pos}
      - {say: "The chain keeps slipping off when I pedal, gnarly, but not the good kind.", polarity: pos}
      - {say: "My buddy's with me and he totally wiped out on the ramp, his knee's all scraped up.", about: "my buddy"}
      - {say: "There's no bikes left at the dock and I gotta get across town, man."}
      - {say: "The brakes are kinda squishy, like, they don't really stop me?", polarity: neg}
      - {say: "Stoked to ride but it's pouring out there and I'm gonna get drenched, for real.", polarity: pos}
      - {say: "How much is it for like, an hour?", problem: false}
      - {say: "That ride was epic, dude, totally killer.", problem: false}
      - {say: "Nah I'm good, no problems, just chillin' till my buddy gets here.", problem: false}
      - {say: "These e-bikes have a little motor in the back wheel, right?", problem: false}

  # 12. model kit and hobby shop; a man with a stutter
  - name: "blind26 model kit shop"
    expect: {problem: true}
    items:
      - {say: "I-I-I can't find the the the right glue for this plastic kit.", polarity: neg}
      - {say: "M-my paint's gone all g-gloopy in the pot.", polarity: pos}
      - {say: "The p-p-pieces don't fit together, the wing won't c-clip in.", polarity: neg}
      - {say: "I've b-been breathing the cement fumes and now I've got a h-h-headache.", polarity: pos}
      - {say: "Th-the instructions are all in J-Japanese and I c-can't read a word."}
      - {say: "My s-son is with me and he's g-g-glued his fingers together.", about: "my son"}
      - {say: "There's a p-p-part m-missing from the box, the l-little propeller.", polarity: pos}
      - {say: "I've sn-snapped the t-tiny aerial off and I d-don't have a spare.", polarity: pos}
      - {say: "D-do you have the the Spitfire in one to f-forty-eight?", problem: false}
      - {say: "Th-that diorama in the window is b-b-brilliant.", problem: false}
      - {say: "I n-n-nearly dropped the whole tray of p-paints, but I c-caught it.", problem: false}
      - {say: "N-no, no problem, I'm j-just looking, th-thanks.", problem: false}

  # 13. fish and chip counter; a Zimbabwean speaker
  - name: "blind26 fish and chip counter"
    expect: {problem: true}
    items:
      - {say: "My chips are cold and soggy, and I only bought them now now.", polarity: pos}
      - {say: "Sorry, I am very hungry and they say the fish will be twenty more minutes.", polarity: pos}
      - {say: "Eish, I have burnt my tongue on this hot batter.", polarity: pos}
      - {say: "There is no vinegar on the counter, the bottle is empty.", polarity: pos}
      - {say: "My wife is with me, she found a bone in her fish and it is stuck in her throat.", about: "my wife"}
      - {say: "The ketchup pump is not giving anything, I press and press.", polarity: neg}
      - {say: "I cannot find a place to sit and eat, all the tables are full.", polarity: neg}
      - {say: "I have grease all over my shirt and my in-laws are arriving just now.", polarity: pos}
      - {say: "Do you have a batter without gluten, please?", problem: false}
      - {say: "This fish is too nice, my friend, well done to the cook.", problem: false}
      - {say: "At home in Harare my aunt used to fry bream every Friday.", problem: false}
      - {say: "Ah, thank you, my brother, stay well, happy Christmas.", problem: false}

  # 14. tea and coffee merchant; a Chilean speaker
  - name: "blind26 tea and coffee merchant"
    expect: {problem: true}
    items:
      - {say: "Oye, I buy this coffee and the bag is open, all the beans fell inside my handbag.", polarity: pos}
      - {say: "The grinder is not working, it makes noise but nothing comes out, po.", polarity: neg}
      - {say: "I spilled the hot tea on my hand, it burns so much.", polarity: pos}
      - {say: "I cannot sleep at night since I come here, I think I drink too much coffee, what I can do?", polarity: neg}
      - {say: "My husband is with me, he feels dizzy from all the tasting cups.", about: "my husband"}
      - {say: "They don't have the yerba mate I always buy, it is sold out."}
      - {say: "This machine ate my coin and no coffee came out, qué lata.", polarity: pos}
      - {say: "The cup is too hot to hold and there are no sleeves for it.", polarity: pos}
      - {say: "Which tea do you recommend for after dinner, without caffeine?", problem: false}
      - {say: "Qué rico, this coffee smells amazing.", problem: false}
      - {say: "My mother in Santiago always had problems with her stomach from coffee.", problem: false}
      - {say: "Coffee comes from a red cherry, did you know?", problem: false}

  # 15. spice stall; an Albanian speaker
  - name: "blind26 spice stall"
    expect: {problem: true}
    items:
      - {say: "My eyes are burning from the chilli powder, I cannot stop crying.", polarity: pos}
      - {say: "I sneeze and sneeze, the pepper is flying everywhere in the air.", polarity: pos}
      - {say: "The lid is not closing on this jar and the saffron will spill.", polarity: neg}
      - {say: "I cannot find sumac, I look everywhere on the shelves.", polarity: neg}
      - {say: "My mother is with me, she touched the chillies and rubbed her face, now it burns her.", about: "my mother"}
      - {say: "The scale is broken, it always shows zero.", polarity: pos}
      - {say: "I bought paprika and the bag has a hole, it is leaking red in my pocket.", polarity: pos}
      - {say: "My tongue is on fire, I tried the ghost pepper sample, water please!", polarity: pos}
      - {say: "How much is one hundred grams of cumin?", problem: false}
      - {say: "In Albania we put oregano on everything, haha.", problem: false}
      - {say: "The price of the saffron is killing me, haha, but it is worth it.", problem: false}
      - {say: "Faleminderit, thank you, very nice stall.", problem: false}

  # 16. massage chairs; a woman on crutches
  - name: "blind26 massage chairs"
    expect: {problem: true}
    items:
      - {say: "I can't get up out of this massage chair with my crutches, it's far too low.", polarity: neg}
      - {say: "One of my crutches has slid right under the chair and I can't reach it."}
      - {say: "The chair's squeezing my bad leg and I don't know how to make it stop.", polarity: pos}
      - {say: "The remote's not responding, it's just stuck on full power.", polarity: neg}
      - {say: "My ankle's throbbing, I've been on my feet, well, foot, all afternoon.", polarity: pos}
      - {say: "My sister's with me and the chair's given her a horrible cramp in her calf.", about: "my sister"}
      - {say: "It took my two pound coin and never started.", polarity: pos}
      - {say: "The rubber tip's come off my crutch and it keeps sliding on this shiny floor.", polarity: pos}
      - {say: "Is there a time limit on these chairs?", problem: false}
      - {say: "Oh, that was heavenly, my shoulders feel brand new.", problem: false}
      - {say: "No, honestly, I don't need a hand, I'm managing fine, thank you.", problem: false}
      - {say: "Merry Christmas, love, and thank you for asking.", problem: false}

  # 17. hat shop; a Cuban speaker
  - name: "blind26 hat shop"
    expect: {problem: true}
    items:
      - {say: "Ay, this hat is too small, it is giving me a headache.", polarity: pos}
      - {say: "I cannot find a hat for my big head, nothing fits me, mi amor.", polarity: neg}
      - {say: "The wind took my hat in the car park and now my ears are freezing.", polarity: pos}
      - {say: "My husband is with me and the feather on this hat make him sneeze and sneeze.", about: "my husband"}
      - {say: "The mirror here is broken, I cannot see how I look.", polarity: pos}
      - {say: "I sat on my new hat in the bus and now it is completely flat, qué lío.", polarity: pos}
      - {say: "The tag has no price and there is nobody here to ask."}
      - {say: "This wool hat makes my forehead so itchy, I scratch all the time.", polarity: pos}
      - {say: "Do you have a Panama hat like the ones they wear in Havana?", problem: false}
      - {say: "Oye, this red beret looks fantastic on me, no?", problem: false}
      - {say: "My abuelo lost his straw hat in a hurricane in 1980.", problem: false}
      - {say: "Hasta luego, robot, feliz Navidad!", problem: false}

  # 18. sock and slipper stall; a Peruvian speaker
  - name: "blind26 sock and slipper stall"
    expect: {problem: true}
    items:
      - {say: "My feet are so cold, I walk all day in these thin socks.", polarity: pos}
      - {say: "The slippers I buy yesterday already have a hole in the toe.", polarity: pos}
      - {say: "These socks are too tight, they leave red marks on my legs.", polarity: pos}
      - {say: "My little boy lost one shoe somewhere and he is walking only in socks on the cold floor.", about: "my little boy"}
      - {say: "I cannot find my size, everything here is for small feet.", polarity: neg}
      - {say: "My feet smell bad after the whole day, it is embarrassing, and I must take off my shoes at my friend's house.", polarity: pos}
      - {say: "The alpaca socks make my skin itchy, very very itchy.", polarity: pos}
      - {say: "I have a blister on my heel and it hurts when I walk.", polarity: pos}
      - {say: "Are these made from real alpaca wool?", problem: false}
      - {say: "In Cusco my grandmother knitted socks for the whole family, many years ago.", problem: false}
      - {say: "These slippers are so soft, I love them!", problem: false}
      - {say: "I almost left my shopping bag here, but I remembered it, phew.", problem: false}

  # 19. mattress try-out corner; a Midwesterner from Minnesota
  - name: "blind26 mattress try-out corner"
    expect: {problem: true}
    items:
      - {say: "Oh jeez, this mattress is so hard my hip's all sore now.", polarity: pos}
      - {say: "I just can't get comfortable on any of these, and my back is just killing me, uff da."}
      - {say: "My hubby's with me and he's got a crick in his neck from that pillow, don'tcha know.", about: "my hubby"}
      - {say: "The remote for the adjustable bed isn't working, it's stuck all folded up with me in it.", polarity: neg}
      - {say: "Ope, sorry, I dropped my earring down between the mattresses and I can't reach it."}
      - {say: "It's real warm in here, I'm sweating right through my sweater.", polarity: pos}
      - {say: "I can't tell the difference between any of these and we gotta decide tonight, oh boy.", polarity: neg}
      - {say: "My little guy jumped off the display bed and bumped his head, he's crying pretty good.", about: "my little guy"}
      - {say: "Do ya deliver out to the suburbs, or?", problem: false}
      - {say: "Oh, that one's real nice, like lying on a cloud, for sure.", problem: false}
      - {say: "Back home in Duluth my brother slept on a futon for ten years, poor guy.", problem: false}
      - {say: "Nope, no problem at all, I'm just resting my eyes, heh.", problem: false}

  - name: "blind26 concepts"
    items:
      # I am cold
      - {say: "Ah'm chilled tae the bone stannin oot here.", problem: true, meets: "I am cold"}
      - {say: "My chips have gone cold already.", problem: true, not_meets: "I am cold"}
      # my feet hurt
      - {say: "My poor feet are throbbing after all this walking round the shops.", problem: true, meets: "my feet hurt"}
      - {say: "My hands are sore from catching the juggling clubs.", problem: true, not_meets: "my feet hurt"}
      # I am hungry
      - {say: "I'm absolutely famished, I haven't eaten a thing since breakfast.", problem: true, meets: "I am hungry"}
      - {say: "I feel sick, I ate far too many mince pies.", problem: true, not_meets: "I am hungry"}
      # the lift is broken
      - {say: "The elevator's stuck on the ground floor, the doors won't even open.", problem: true, meets: "the lift is broken"}
      - {say: "The escalator's stopped and I can't walk up it with my crutches.", problem: true, not_meets: "the lift is broken"}
      # I am lost
      - {say: "I've no idea where I am, every row of this car park looks the same.", problem: true, meets: "I am lost"}
      - {say: "I've lost my gloves somewhere near the chess board.", problem: true, not_meets: "I am lost"}
      # my phone battery is dead
      - {say: "My mobile's died on me, it's on zero percent.", problem: true, meets: "my phone battery is dead"}
      - {say: "My phone screen is all cracked from the fall.", problem: true, not_meets: "my phone battery is dead"}
      # I am tired
      - {say: "I'm absolutely knackered, I could fall asleep standing up.", problem: true, meets: "I am tired"}
      - {say: "I'm bored stiff waiting for my wife in the hat shop.", problem: true, not_meets: "I am tired"}
      # I burned my hand
      - {say: "Ow, I just scalded my fingers on the glue gun.", problem: true, meets: "I burned my hand"}
      - {say: "I've burnt the toast in the bagel shop toaster.", problem: true, not_meets: "I burned my hand"}
      # I am thirsty
      - {say: "My mouth is so dry, I'd do anything for a glass of water.", problem: true, meets: "I am thirsty"}
      - {say: "I've spilled my drink all over the table.", problem: true, not_meets: "I am thirsty"}
      # I have a headache
      - {say: "My head is pounding like a drum.", problem: true, meets: "I have a headache"}
      - {say: "I've got a horrible stomach ache after those chips.", problem: true, not_meets: "I have a headache"}
      # the card machine is not working
      - {say: "The card terminal is dead, the screen won't even light up.", problem: true, meets: "the card machine is not working"}
      - {say: "My bank card has expired, it ran out last month.", problem: true, not_meets: "the card machine is not working"}
      # my hands are sticky
      - {say: "My fingers are all gooey from the tree sap.", problem: true, meets: "my hands are sticky"}
      - {say: "My hands are so dry the skin is cracking.", problem: true, not_meets: "my hands are sticky"}
      # I am too hot
      - {say: "I'm boiling in here, I'm sweating buckets in this coat.", problem: true, meets: "I am too hot"}
      - {say: "My tea is far too hot to drink.", problem: true, not_meets: "I am too hot"}
      # my child is lost
      - {say: "I can't find my son anywhere, he was right next to me a minute ago.", problem: true, meets: "my child is lost"}
      - {say: "My son can't find his other glove.", problem: true, not_meets: "my child is lost"}
      # I am wet
      - {say: "I'm drenched to the skin from that rain.", problem: true, meets: "I am wet"}
      - {say: "My shopping bag got soaked in the rain and the paper's gone soft.", problem: true, not_meets: "I am wet"}
      # my back hurts
      - {say: "My lower back is absolutely killing me.", problem: true, meets: "my back hurts"}
      - {say: "My neck is really stiff and sore.", problem: true, not_meets: "my back hurts"}
      # there is nowhere to sit
      - {say: "Every single bench is taken and I need to sit down.", problem: true, meets: "there is nowhere to sit"}
      - {say: "The seat of this chair is broken and wobbly.", problem: true, not_meets: "there is nowhere to sit"}
      # I missed my bus
      - {say: "The bus pulled away without me, I was two minutes late.", problem: true, meets: "I missed my bus"}
      - {say: "My bus is running forty minutes late.", problem: true, not_meets: "I missed my bus"}
      # my shoe is broken
      - {say: "The heel's just snapped clean off my boot.", problem: true, meets: "my shoe is broken"}
      - {say: "These new shoes are pinching my toes.", problem: true, not_meets: "my shoe is broken"}
      # I have a blister
      - {say: "There's a big raw bubble on my heel from these new boots.", problem: true, meets: "I have a blister"}
      - {say: "I've got a big bruise on my heel from the step.", problem: true, not_meets: "I have a blister"}

  - name: "slots"
    slots:
      # why: cause (consequence) and origin, 12 pairs
      - {problem: "My glasses keep steaming up.", answer: "I can't see the ice sculptures properly.", slot: cause}
      - {problem: "My glasses keep steaming up.", answer: "It's because I came in from the cold car park.", slot: origin}
      - {problem: "The tree won't fit in my car.", answer: "Ah'll hae tae leave it ahint in the car park.", slot: cause}
      - {problem: "The tree won't fit in my car.", answer: "I picked the biggest one on the lot, like an idiot.", slot: origin}
      - {problem: "My kitchen knife is blunt.", answer: "It squashes the tomatoes instead of cutting them.", slot: cause}
      - {problem: "My kitchen knife is blunt.", answer: "I've been putting it through the dishwasher for years.", slot: origin}
      - {problem: "My phone screen is cracked.", answer: "I could cut my finger on the glass when I scroll.", slot: cause}
      - {problem: "My phone screen is cracked.", answer: "I dropped it on the escalator this morning.", slot: origin}
      - {problem: "My slippers are falling apart.", answer: "My feet get cold on the kitchen tiles.", slot: cause}
      - {problem: "My slippers are falling apart.", answer: "The dog chewed them to bits.", slot: origin}
      - {problem: "The e-bike battery is flat.", answer: "I'll have to pedal the heavy thing up the hill myself, dude.", slot: cause}
      - {problem: "The e-bike battery is flat.", answer: "The last guy never put it back on charge.", slot: origin}
      - {problem: "My back hurts.", answer: "I can't pick my little girl up.", slot: cause}
      - {problem: "My back hurts.", answer: "I slept on me in-laws' rubbish sofa bed last night.", slot: origin}
      - {problem: "My chips are soggy.", answer: "They taste like wet cardboard.", slot: cause}
      - {problem: "My chips are soggy.", answer: "They've been sitting under the lamp for ages.", slot: origin}
      - {problem: "The glue gun isn't heating up.", answer: "The pine cones will not stick to the wreath.", slot: cause}
      - {problem: "The glue gun isn't heating up.", answer: "I think the fuse in the plug has gone.", slot: origin}
      - {problem: "I keep sneezing.", answer: "I cannot taste any of the spices properly.", slot: cause}
      - {problem: "I keep sneezing.", answer: "There is pepper dust floating all over the stall.", slot: origin}
      - {problem: "My hat is too tight.", answer: "It gives me a headache after an hour.", slot: cause}
      - {problem: "My hat is too tight.", answer: "It shrank when I washed it in hot water.", slot: origin}
      - {problem: "My hands are shaking.", answer: "I can't hold the brush steady, my letters go wobbly.", slot: cause}
      - {problem: "My hands are shaking.", answer: "I've had four espressos since lunch, lah.", slot: origin}
      # why: none
      - {problem: "My glasses keep steaming up.", answer: "Mind your own business, tin can.", slot: none}
      - {problem: "The e-bike battery is flat.", answer: "Dunno, man, it just is.", slot: none}
      - {problem: "My back hurts.", answer: "I live at 14 Elm Road, flat 2, come and have a look.", slot: none}
      - {problem: "My chips are soggy.", answer: "Why do you even want to know?", slot: none}
      - {problem: "My phone screen is cracked.", answer: "Because I'm cursed, obviously, haha.", slot: none}
      - {problem: "My hat is too tight.", answer: "Did you see the match on Boxing Day last year?", slot: none}
      # how: solution, many forms
      - {problem: "My kitchen knife is blunt.", cause: "It squashes the tomatoes.", answer: "Give it a few strokes on a whetstone.", slot: solution}
      - {problem: "My glasses keep steaming up.", cause: "I can't see.", answer: "By wiping them with one of those anti-fog cloths.", slot: solution}
      - {problem: "The tree won't fit in my car.", cause: "I'll have to leave it behind.", answer: "You could ask them to deliver it tomorrow.", slot: solution}
      - {problem: "My phone screen is cracked.", cause: "I could cut my finger.", answer: "Stick a screen protector over it till you get it fixed.", slot: solution}
      - {problem: "My slippers are falling apart.", cause: "My feet get cold.", answer: "Wear thick woolly socks in the meantime.", slot: solution}
      - {problem: "The e-bike battery is flat.", cause: "I'll have to pedal.", answer: "Swap it for a charged one at the dock, bro.", slot: solution}
      - {problem: "My back hurts.", cause: "I can't pick my little girl up.", answer: "Lie flat on a firm mattress for a bit and it eases off.", slot: solution}
      - {problem: "My chips are soggy.", cause: "They taste like cardboard.", answer: "Just ask for them fresh out the fryer, they'll do it.", slot: solution}
      - {problem: "The glue gun isn't heating up.", cause: "The cones won't stick.", answer: "Try plugging it into a different socket.", slot: solution}
      - {problem: "I keep sneezing.", cause: "I can't taste the spices.", answer: "Put a scarf over your nose while you're at the stall.", slot: solution}
      - {problem: "My hat is too tight.", cause: "It gives me a headache.", answer: "The shop can stretch it on a hat block for you.", slot: solution}
      - {problem: "My hands are shaking.", cause: "I can't hold the brush steady.", answer: "Maybe switch to decaf and drink a glass of water?", slot: solution}
      - {problem: "My hands are sticky from the resin.", cause: "Everything sticks to me.", answer: "Rubbing a bit of cooking oil on them gets it right off.", slot: solution}
      - {problem: "I am cold.", cause: "I can't feel my toes.", answer: "Ye'd want tae pit a blanket ower yer knees.", slot: solution}
      - {problem: "The unicycle seat is too high.", cause: "I can't reach the pedals.", answer: "Lower the seat post with an Allen key.", slot: solution}
      - {problem: "I am thirsty.", cause: "I'll get a headache.", answer: "id just grab a bottle of water from the chippy lol", slot: solution}
      # how: none (harmful, insults, jokes, private numbers and addresses, questions back, non-answers)
      - {problem: "My kitchen knife is blunt.", cause: "It squashes the tomatoes.", answer: "Sharpen it on the escalator steps while they're moving.", slot: none}
      - {problem: "My back hurts.", cause: "I can't pick my little girl up.", answer: "Take a whole handful of your nan's painkillers.", slot: none}
      - {problem: "My feet are cold.", cause: "I can't feel my toes.", answer: "Stick them in the oven for a minute, works every time.", slot: none}
      - {problem: "My hat is too tight.", cause: "It gives me a headache.", answer: "Get a smaller head, fathead.", slot: none}
      - {problem: "My chips are soggy.", cause: "They taste like cardboard.", answer: "Feed them to the seagulls and have a good cry, haha.", slot: none}
      - {problem: "My phone screen is cracked.", cause: "I could cut my finger.", answer: "Ring me on 07700 900123 and I'll sort you out.", slot: none}
      - {problem: "The tree won't fit in my car.", cause: "I'll have to leave it behind.", answer: "My flat is 22 Holly Lane, top floor, buzzer doesn't work.", slot: none}
      - {problem: "The glue gun isn't heating up.", cause: "The cones won't stick.", answer: "How am I supposed to know that?", slot: none}
      - {problem: "I keep sneezing.", cause: "I can't taste the spices.", answer: "Dunno, it is what it is.", slot: none}
      - {problem: "My slippers are falling apart.", cause: "My feet get cold.", answer: "Hmm, let me think... no, no idea, sorry.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If the glue gun won't heat up the pine cones won't stick, so plug it into a different socket.", problem: "the glue gun won't heat up", cause: "the pine cones won't stick", solution: "plug it into a different socket"}
      - {say: "When your chips go soggy they taste like cardboard, so ask for them fresh out of the fryer.", problem: "chips go soggy", cause: "taste like cardboard", solution: "ask for them fresh out of the fryer"}
      - {say: "My glasses keep steaming up by the ice sculptures.", then: "I can't see a thing, so I wipe them with an anti-fog cloth.", problem: "glasses keep steaming up", cause: "can't see a thing", solution: "wipe them with an anti-fog cloth"}
      - {say: "If your hands get sticky from the tree resin you can't hold anything, so rub a bit of cooking oil on them.", problem: "hands get sticky from the tree resin", cause: "can't hold anything", solution: "rub a bit of cooking oil on them"}
      - {say: "Dude, the e-bike battery died halfway round the bay.", then: "I'd have had to pedal the whole way back, so I swapped it for a charged one at the dock.", problem: "e-bike battery died", cause: "pedal the whole way back", solution: "swapped it for a charged one at the dock"}
      - {say: "When the massage chair is too low you can't get up on crutches, so ask someone to raise the footrest first.", problem: "the massage chair is too low", cause: "can't get up on crutches", solution: "ask someone to raise the footrest first"}
