# Language evaluation set "blind23".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicons, tests, other evaluation sets,
# READMEs or git history of the project were read, and the system was not run. Every utterance
# was written as real people talk, not from any word list.
#
# Settings: bathroom showroom, carpet and flooring shop, paint-mixing counter, camera shop,
#   tanning salon, dog-friendly cafe, waffle stand, hot tub showroom, indoor surf simulator,
#   rooftop terrace bar in winter, bumper cars, face painting for kids, balloon modeller,
#   snow globe workshop, Christmas light maze, letters-to-Santa post box, pawnbroker,
#   free blood pressure check stand, a queue for a console launch at midnight.
# Speakers: Cornish, Bristolian, Northern Irish, New Zealand, American Southern, Ghanaian;
#   Turkish, Ukrainian and Vietnamese learners of English; a Punjabi-speaking grandmother with
#   her granddaughter translating; a wheelchair user; a man with a hangover; a nurse after a
#   night shift; a teenager with a broken arm; a grandfather with hearing aids.
# Mixed in: typos, missing apostrophes, text speak, hedges, rambling, politeness, sarcasm,
#   companions' troubles, two troubles in one sentence, Christmas Eve shopping mood.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with
#                    them, here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words, negated trouble ("nothing wrong"), facts nobody is troubled
#                    by, thanks and goodbyes.
#   about: whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working),
#             pos otherwise; only where clear (left out where two troubles or mixed).
#   meets = a plain concept the utterance's problem is an instance of (said plainly, e.g.
#           "I am cold", "my feet hurt", "the lift is broken"); not_meets = a near miss it must
#           not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence,
#          origin = where it came from, none = refusal/joke/insult/private info/unrelated/
#          dunno/question. With a cause given, the answer to "How can it be solved?":
#          solution = a fix, none = as above (and harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.
#
# Sizes: 19 setting sections x 12 items (8 problems, 4 non-problems each), 42 concept items
# (21 concepts, one meets and one near-miss not_meets each), 56 slot tests, 6 lessons.
sections:
  - name: "blind23 bathroom showroom"
    expect: {problem: true}
    items:
      - {say: "Sorry to be a pain, but my hearing aid keeps whistling in here, it's all these tiles echoing.", polarity: pos}
      - {say: "The display toilets are all roped off and I'm absolutely bursting, where's the real one?", polarity: pos}
      - {say: "I cant get my chair round the back of them shower screens, the gap's too narrow.", polarity: neg}
      - {say: "My wife's come over all dizzy, she's sat on the edge of that bath white as a sheet.", about: "my wife"}
      - {say: "dropped my reading glasses down behind the vanity unit and i cant reach em", polarity: neg}
      - {say: "I've only gone and lost the brochure with all me measurements wrote in it, proper teasy I am.", polarity: pos}
      - {say: "This sample tap won't stop dripping on my good shoes.", polarity: neg}
      - {say: "Been stood here twenty minutes and not one person's come to serve us, on Christmas Eve an' all."}
      - {say: "Do these freestanding baths come in any colour other than white?", problem: false}
      - {say: "Oh lovely, that walk-in shower's exactly what Mum needs, we'll take it.", problem: false}
      - {say: "We had water coming through the kitchen ceiling back in 2019, what a nightmare that was.", problem: false}
      - {say: "Nothing wrong with our old bathroom really, I just fancy a change.", problem: false}

  - name: "blind23 carpet and flooring shop"
    expect: {problem: true}
    items:
      - {say: "Alright my lover, where's the toilets to? I'm desperate.", polarity: pos}
      - {say: "These roll ends are gert heavy and my back's gone, I can't lift 'em into the car."}
      - {say: "I've come straight off a night shift and I'm that tired I nearly dropped off on the rug display.", polarity: pos}
      - {say: "My little boy's given himself a carpet burn sliding about on the samples, look at his knee.", about: "my little boy"}
      - {say: "The card machine won't take my card, keeps saying declined.", polarity: neg}
      - {say: "I measured the hallway wrong and now I'm a whole metre short of lino.", polarity: pos}
      - {say: "It stinks of carpet glue in here and I've got a thumping headache from it.", polarity: pos}
      - {say: "me phones dead and I need to send my husband the room sizes", polarity: pos}
      - {say: "Cheers, that's gert lush, we'll have the grey one.", problem: false}
      - {say: "What's the difference between laminate and vinyl plank, then?", problem: false}
      - {say: "My sister had her whole house carpeted last year and hated every inch of it.", problem: false}
      - {say: "I'm not fussed about the price, honestly, it's just the colour I care about.", problem: false}

  - name: "blind23 paint-mixing counter"
    expect: {problem: true}
    items:
      - {say: "I've got paint all down my good coat, so I have, the lid came off the tin.", polarity: pos}
      - {say: "The colour yous mixed is nothing like the wee card I brought in."}
      - {say: "cant carry two tins with this cast on, my arm's in bits", polarity: neg}
      - {say: "Your shaker machine's broke, it's not shaking the tin at all.", polarity: neg}
      - {say: "The wee lad's got white emulsion right through his hair and his mammy'll kill me.", about: "the wee lad"}
      - {say: "I'm foundered standing at this counter, there's a wild draught from that door.", polarity: pos}
      - {say: "I've lost the receipt with the colour code on it and I need the exact same shade again.", polarity: pos}
      - {say: "Them fumes are making me feel sick, honest to God.", polarity: pos}
      - {say: "That's the exact green I was after, dead on, thanks very much.", problem: false}
      - {say: "How long does it take to mix a litre?", problem: false}
      - {say: "The painter we had in the summer made a right mess of the skirting boards.", problem: false}
      - {say: "I'm away to paint the town red tonight, it's Christmas Eve!", problem: false}

  - name: "blind23 camera shop"
    expect: {problem: true}
    items:
      - {say: "Y'all, my camera battery done died right before the kids' picture with Santa.", polarity: pos}
      - {say: "My lens is all fogged up from coming in outta the cold.", polarity: pos}
      - {say: "I cannot turn on the camera, maybe it is broken.", polarity: neg}
      - {say: "My memory card is full already, I cannot take more picture."}
      - {say: "I was fixin' to print these for Grandma but the photo booth ate my money.", polarity: pos}
      - {say: "My husband's gone and caught his thumb in the tripod, it's swellin' up something awful.", about: "my husband"}
      - {say: "The screen's cracked and I can't see what I'm shooting."}
      - {say: "My hands shake so bad every photo come out blurry.", polarity: pos}
      - {say: "Do you sell film for the old Polaroid cameras?", problem: false}
      - {say: "This is the prettiest camera I ever held, I'm tickled pink.", problem: false}
      - {say: "I almost dropped it in the fountain but I caught it just in time.", problem: false}
      - {say: "Thank you kindly, y'all have a merry Christmas now.", problem: false}

  - name: "blind23 tanning salon"
    expect: {problem: true}
    items:
      - {say: "I am burned, my shoulders is very red and hot.", polarity: pos}
      - {say: "The bed is not switching on, and I paid already.", polarity: neg}
      - {say: "These goggles too small for me, they are hurting my eyes.", polarity: pos}
      - {say: "Mate, the lights in here are killing me, I'm so hungover.", polarity: pos}
      - {say: "I've got streaky orange patches all over my hands from the spray tan.", polarity: pos}
      - {say: "I think I'm dehydrated, feel like I'm gonna pass out, is there water anywhere?", polarity: pos}
      - {say: "My friend is still in the booth and she says the fan doesn't work, she is cooking in there.", about: "my friend", polarity: neg}
      - {say: "The locker won't open and all my clothes are in it.", polarity: neg}
      - {say: "What is the price for twelve minutes?", problem: false}
      - {say: "My colour came out perfect, I am very happy.", problem: false}
      - {say: "My girlfriend went to Antalya in August and got sunburnt.", problem: false}
      - {say: "Nothing is hurting, I only want to ask about the lotion.", problem: false}

  - name: "blind23 dog-friendly cafe"
    expect: {problem: true}
    items:
      - {say: "My dog's bowl is empty and she's panting heaps, could she get some water?", about: "my dog", polarity: pos}
      - {say: "The tables are all too low, I can't get my chair under any of them."}
      - {say: "Some other dog's just nicked my toastie right off the plate, unreal.", polarity: pos}
      - {say: "Someone's knocked my flat white all over my lap.", polarity: pos}
      - {say: "My pup's shaking like a leaf, the hand dryer's scared the life out of him.", about: "my pup", polarity: pos}
      - {say: "I'm allergic to dogs and my eyes are streaming, didn't realise it was that kind of cafe.", polarity: pos}
      - {say: "The ramp at the side door's blocked with pushchairs so I cant get in."}
      - {say: "My lead's snapped and he keeps trying to bolt for the door.", polarity: pos}
      - {say: "Sweet as, cheers for the biscuit for the dog, eh.", problem: false}
      - {say: "Do you guys do oat milk?", problem: false}
      - {say: "Our old dog back home used to hate cafes, bless him.", problem: false}
      - {say: "It's a dog's life, eh, shopping on Christmas Eve.", problem: false}

  - name: "blind23 waffle stand"
    expect: {problem: true}
    items:
      - {say: "Please, I have burned my tongue on the chocolate, it is too hot.", polarity: pos}
      - {say: "Chale, this queue is too long and my bus is leaving at four.", polarity: pos}
      - {say: "My nani says the waffle is too hard for her teeth, she can't bite into it.", about: "my nani"}
      - {say: "Nani's saying her sugar's gone low and she's all shaky, can we sit down somewhere?", about: "Nani"}
      - {say: "Ei! The sauce has dripped all down my sleeve.", polarity: pos}
      - {say: "They gave me the one with nuts and I said no nuts, I'm allergic.", polarity: pos}
      - {say: "I have no change and the machine does not take card."}
      - {say: "the napkins have finished and my hands are so sticky"}
      - {say: "How much is the one with strawberries, please?", problem: false}
      - {say: "This waffle is sweet too much, I like it!", problem: false}
      - {say: "My nani says she used to make parathas every morning back in Amritsar.", problem: false}
      - {say: "Okay, thank you, I'm coming.", problem: false}

  - name: "blind23 hot tub showroom"
    expect: {problem: true}
    items:
      - {say: "Can't hear a word the salesman's saying over them bubbles, my hearing aid picks it all up.", polarity: neg}
      - {say: "My hearing aid batteries have just gone flat, second time today.", polarity: pos}
      - {say: "I've slipped on the wet floor by the demo tub and gone over on my ankle.", polarity: pos}
      - {say: "The grandchildren have soaked their coats splashing in the display one.", about: "the grandchildren"}
      - {say: "It's proper close in here, my glasses keep steaming up.", polarity: pos}
      - {say: "I've locked the keys in the van and the dog's still in there, I'm in a right state."}
      - {say: "Where's the toilets to, I've been holding on since Truro.", polarity: pos}
      - {say: "The lady said someone'd come back with a price and nobody ever did."}
      - {say: "Does it come with a cover or is that extra?", problem: false}
      - {say: "My neighbour's hot tub flooded his garden years ago.", problem: false}
      - {say: "I nearly went in head first but my son grabbed me, no harm done.", problem: false}
      - {say: "Lovely bit of kit, that. Merry Christmas, my 'ansum.", problem: false}

  - name: "blind23 indoor surf simulator"
    expect: {problem: true}
    items:
      - {say: "I cant go on the wave with my cast, it's not allowed to get wet.", polarity: neg}
      - {say: "my cast is sooo itchy i'm literally going insane", polarity: pos}
      - {say: "I swallowed half the pool and now there's water stuck in my ear.", polarity: pos}
      - {say: "The changing room's freezing and my togs are still soaking.", polarity: pos}
      - {say: "My mate's wiped out and reckons he's done his wrist, he's holding it all funny.", about: "my mate"}
      - {say: "The leash on my board snapped so I keep losing it.", polarity: pos}
      - {say: "The showers in the boys' changing room don't get warm at all.", polarity: neg}
      - {say: "I'm so bored just watching, I've got an hour with nothing to do.", polarity: pos}
      - {say: "What's the minimum age for the stand-up session?", problem: false}
      - {say: "That was the sickest ride ever, bro!", problem: false}
      - {say: "I broke my other arm when I was nine, on a trampoline.", problem: false}
      - {say: "I'm not scared at all, just waiting for my turn.", problem: false}

  - name: "blind23 rooftop terrace bar in winter"
    expect: {problem: true}
    items:
      - {say: "The heater above my table is not working, it is very cold.", polarity: neg}
      - {say: "The wind just blew my hat off over the railing.", polarity: pos}
      - {say: "I am shivering, I did not bring warm jacket."}
      - {say: "My fingers are numb, I can barely hold my glass."}
      - {say: "Y'all, my date's teeth are chattering, she's freezing half to death out here.", about: "my date"}
      - {say: "The blankets are all taken and it's fixin' to snow.", polarity: pos}
      - {say: "The glass door to go back inside is locked, we're stuck out here.", polarity: pos}
      - {say: "I think I lose my phone somewhere on this terrace.", polarity: pos}
      - {say: "What time is the fireworks tonight?", problem: false}
      - {say: "The view is so beautiful from here, I am happy I came.", problem: false}
      - {say: "My brother in Kyiv says it is minus fifteen there today.", problem: false}
      - {say: "Lord, that mulled wine is to die for.", problem: false}

  - name: "blind23 bumper cars"
    expect: {problem: true}
    items:
      - {say: "My car not moving, I press the pedal many time.", polarity: neg}
      - {say: "Somebody bump me very hard, now my neck is pain.", polarity: pos}
      - {say: "Every bump's going straight through my skull, I should never have had them shots last night.", polarity: pos}
      - {say: "My son is crying because he lost the ticket, now he cannot ride.", about: "my son"}
      - {say: "The seatbelt won't click in.", polarity: neg}
      - {say: "I've whacked my knee on the steering wheel and it's swelling up.", polarity: pos}
      - {say: "I feel very sick from all the spinning, I want to vomit.", polarity: pos}
      - {say: "My earring fell off in the car and I can't find it."}
      - {say: "How many ride I get for five pound?", problem: false}
      - {say: "So fun, I beat my husband three times!", problem: false}
      - {say: "I nearly threw up on the waltzer but I was fine in the end.", problem: false}
      - {say: "Bye bye, thank you, see you.", problem: false}

  - name: "blind23 face painting for kids"
    expect: {problem: true}
    items:
      - {say: "My daughter is crying because the paint is stinging her eyes.", about: "my daughter"}
      - {say: "My small girl's cheek is coming up in red spots, I think she's allergic to the paint.", about: "my small girl"}
      - {say: "I've done a twelve-hour shift and been stood in this queue forty minutes, my feet are killing me.", polarity: pos}
      - {say: "My boy's tiger face has smudged all over his new white jumper.", about: "my boy"}
      - {say: "I've got face paint all over my scrubs and I'm due back on the ward at seven.", polarity: pos}
      - {say: "My niece's unicorn won't wash off her forehead and we've a party in an hour.", about: "my niece", polarity: neg}
      - {say: "There's nowhere to sit and I'm about to fall asleep on my feet.", polarity: pos}
      - {say: "Chale, my phone battery is dead and I wanted to take her photo.", polarity: pos}
      - {say: "Can she have a butterfly instead of a spider?", problem: false}
      - {say: "She looks beautiful, the lady is very talented.", problem: false}
      - {say: "My sister's kids had face paint at a wedding last summer and cried all night.", problem: false}
      - {say: "No tears today, she's been brilliant.", problem: false}

  - name: "blind23 balloon modeller"
    expect: {problem: true}
    items:
      - {say: "The balloon dog popped and my son is crying very much.", about: "my son"}
      - {say: "I am scared from the popping, it is very loud for me.", polarity: pos}
      - {say: "My wee girl let go of her balloon and it's stuck up on the ceiling.", about: "my wee girl"}
      - {say: "The balloon sword he made us won't stay blown up.", polarity: neg}
      - {say: "I have latex allergy and now my hands are itching.", polarity: pos}
      - {say: "The wee man's wrapped the string round his finger too tight and it's gone purple.", about: "the wee man"}
      - {say: "I cannot fit the balloon in the car, it is too big.", polarity: neg}
      - {say: "I'm scundered, my balloon's floated off in front of everybody.", polarity: pos}
      - {say: "Can he make a reindeer? For Christmas?", problem: false}
      - {say: "That's class, so it is, he's some man for the balloons.", problem: false}
      - {say: "When I was small I cried every time a balloon popped.", problem: false}
      - {say: "The balloon man says he's done four hundred balloons today.", problem: false}

  - name: "blind23 snow globe workshop"
    expect: {problem: true}
    items:
      - {say: "My snow globe is leaking water from the bottom.", polarity: pos}
      - {say: "The glue is not drying and my little figure keeps falling over inside.", polarity: neg}
      - {say: "I cut my finger on the glass, it is bleeding.", polarity: pos}
      - {say: "The glitter's gone all clumpy and sunk, it won't swirl about.", polarity: neg}
      - {say: "My son spilled the water on his trousers and now he is wet and cold.", about: "my son"}
      - {say: "The lid don't screw on proper, it's gone cross-threaded.", polarity: neg}
      - {say: "there's a massive air bubble in mine and it looks rubbish", polarity: pos}
      - {say: "Mine's still setting and my bus is in ten minutes, I can't carry it wet."}
      - {say: "How many days I must wait before I can shake it?", problem: false}
      - {say: "It is so beautiful, like real snow in Kharkiv.", problem: false}
      - {say: "The one I made last year broke in the post to my auntie.", problem: false}
      - {say: "Snowed under at work all week, me, so this is a nice break.", problem: false}

  - name: "blind23 Christmas light maze"
    expect: {problem: true}
    items:
      - {say: "There's a step at the exit of the maze and I can't get my chair over it.", polarity: neg}
      - {say: "Them flashing lights are giving me a migraine.", polarity: pos}
      - {say: "We've been going round in circles for twenty minutes, we're properly lost.", polarity: pos}
      - {say: "My boy let go of my hand and I can't see him anywhere!", about: "my boy"}
      - {say: "The path's icy by the reindeer bit and I've gone flat on my backside.", polarity: pos}
      - {say: "My chair's battery is nearly flat and this maze is massive.", polarity: pos}
      - {say: "It's too dark to see the arrows, I keep taking wrong turns.", polarity: pos}
      - {say: "Y'all, my mama's knees are giving out, she needs to sit a spell.", about: "my mama"}
      - {say: "How long does it take to get through, roughly?", problem: false}
      - {say: "Wow, the tunnel of lights is stunning, eh.", problem: false}
      - {say: "We got lost in here last year but found the way out in the end.", problem: false}
      - {say: "I'm not lost, just taking the scenic route, ha.", problem: false}

  - name: "blind23 letters-to-Santa post box"
    expect: {problem: true}
    items:
      - {say: "My granddaughter's in tears, she's posted her letter without putting her name on it.", about: "my granddaughter"}
      - {say: "The slot of the post box is too high, my son cannot reach.", about: "my son", polarity: neg}
      - {say: "Pardon? I can't hear what the elf's saying, my hearing aids just buzz with that music.", polarity: neg}
      - {say: "Nani wants to write one for my little cousin but she can't write in English, can you help her?", about: "Nani", polarity: neg}
      - {say: "I forget my pen, and my daughter want to write the letter now.", polarity: pos}
      - {say: "The box is full up and the letters are falling out all over the floor.", polarity: pos}
      - {say: "We've dropped his letter in a puddle and the ink's all run.", polarity: pos}
      - {say: "I've lost my grandson's list and I need it for the shops before they shut tonight.", polarity: pos}
      - {say: "When does Father Christmas write back?", problem: false}
      - {say: "Lovely idea, this, the kiddies love it.", problem: false}
      - {say: "I wrote to Father Christmas in 1952 and never got an answer.", problem: false}
      - {say: "Nothing to complain about, just posting the letter, thanks.", problem: false}

  - name: "blind23 pawnbroker"
    expect: {problem: true}
    items:
      - {say: "They won't take my ring cos I ain't got no ID on me.", polarity: neg}
      - {say: "I need money for the presents and my card is blocked."}
      - {say: "The man says my gold chain is fake, I don't understand, it was my grandmother's."}
      - {say: "Me phone's got no signal in here and I need to ring me bank.", polarity: neg}
      - {say: "I lost the pawn ticket, how I get my guitar back now?", polarity: pos}
      - {say: "They shut at five and my mum's ring is still in there, I need it for tomorrow.", polarity: pos}
      - {say: "Pawned my watch last night when I was hammered and now I can't afford to get it back."}
      - {say: "My head's pounding and the bloke behind the counter's talking at a hundred miles an hour."}
      - {say: "What would you give me for a PlayStation with two controllers?", problem: false}
      - {say: "Got a proper good price for the bike, gert lush.", problem: false}
      - {say: "My grandad pawned his medals after the war.", problem: false}
      - {say: "Is okay, I don't need a loan today, only looking.", problem: false}

  - name: "blind23 free blood pressure check stand"
    expect: {problem: true}
    items:
      - {say: "The cuff's too small for my arm, it won't do up.", polarity: neg}
      - {say: "My nani's reading came out really high and now she's panicking.", about: "my nani"}
      - {say: "I am feeling dizzy after I stand up from the chair.", polarity: pos}
      - {say: "The machine keeps saying error, it doesnt give me any number.", polarity: neg}
      - {say: "Third night shift in a row and I've left my own tablets at home.", polarity: pos}
      - {say: "My husband here has gone very pale, he says his chest is tight.", about: "my husband"}
      - {say: "Every time I see the machine my heart goes fast, so my reading always comes out wrong.", polarity: pos}
      - {say: "The queue's massive and my parking runs out in five minutes.", polarity: pos}
      - {say: "Is it free for everybody, also for tourists?", problem: false}
      - {say: "One twenty over eighty, happy days!", problem: false}
      - {say: "My father had very high pressure when he was alive.", problem: false}
      - {say: "My heart's broken, Leeds lost again, ha.", problem: false}

  - name: "blind23 queue for a console launch at midnight"
    expect: {problem: true}
    items:
      - {say: "Been in this queue six hours and my phone's just died.", polarity: pos}
      - {say: "I'm starving but if I leave the line I lose my spot."}
      - {say: "My little brother's fallen asleep on the floor and he's freezing.", about: "my little brother"}
      - {say: "cant hold my preorder slip and my drink with this cast, dropped both lol"}
      - {say: "The guy behind keeps shoving and my arm is really sore now.", polarity: pos}
      - {say: "bruh the shop says my preorder isnt showing up on their system", polarity: neg}
      - {say: "I need the toilet so bad but I don't want to lose my place.", polarity: pos}
      - {say: "Y'all, the heater's broke out here and I can't feel my toes."}
      - {say: "What time do they actually open the doors?", problem: false}
      - {say: "GOT IT!!! first one in the whole mall lets gooo", problem: false}
      - {say: "Last launch I queued for, some guy fainted, it was mad.", problem: false}
      - {say: "The wait's killing me, I can't wait to play it!", problem: false}

  - name: "blind23 concepts"
    items:
      - {say: "I'm foundered, that wind off the roof goes right through me.", problem: true, meets: "I am cold"}
      - {say: "The chips they gave me are cold in the middle.", problem: true, not_meets: "I am cold"}
      - {say: "I've been on my feet all night on the ward and they're throbbing.", problem: true, meets: "my feet hurt"}
      - {say: "My shoes are soaked through from the car park puddles.", problem: true, not_meets: "my feet hurt"}
      - {say: "The lift's out of order again, there's a sign stuck on it.", problem: true, meets: "the lift is broken"}
      - {say: "The lift's rammed, we've let three of them go past already.", problem: true, not_meets: "the lift is broken"}
      - {say: "I'm parched, my mouth's like sandpaper.", problem: true, meets: "I am thirsty"}
      - {say: "I've spilt my whole bottle of water down my jeans.", problem: true, not_meets: "I am thirsty"}
      - {say: "My head's banging, I can barely see straight.", problem: true, meets: "I have a headache"}
      - {say: "This self-checkout's doing my head in, it keeps saying unexpected item.", problem: true, not_meets: "I have a headache"}
      - {say: "I'm cream crackered, been up since four with the baby.", problem: true, meets: "I am tired"}
      - {say: "The tyre on the buggy's gone flat.", problem: true, not_meets: "I am tired"}
      - {say: "Me mobile's conked out, there's no charge left in it at all.", problem: true, meets: "my phone battery is dead"}
      - {say: "I've cracked the screen on my phone, look at it.", problem: true, not_meets: "my phone battery is dead"}
      - {say: "I haven't a clue where I am, every corridor looks the same.", problem: true, meets: "I am lost"}
      - {say: "I've lost one of my gloves somewhere.", problem: true, not_meets: "I am lost"}
      - {say: "I can't find my son, he was right behind me a second ago.", problem: true, meets: "my child is lost"}
      - {say: "My son's lost his shoe on the escalator.", problem: true, about: "my son", not_meets: "my child is lost"}
      - {say: "I'm bursting for a wee.", problem: true, meets: "I need the toilet"}
      - {say: "The ladies' toilets are flooded, there's water everywhere.", problem: true, not_meets: "I need the toilet"}
      - {say: "I'm starving, I haven't eaten since breakfast.", problem: true, meets: "I am hungry"}
      - {say: "The baby's hungry and I've come out without her bottle.", problem: true, about: "the baby", not_meets: "I am hungry"}
      - {say: "My back's killing me from lugging all these bags.", problem: true, meets: "my back hurts"}
      - {say: "My back's against the wall with all these bills, honestly.", problem: false, not_meets: "my back hurts"}
      - {say: "I'm drenched through, it's chucking it down outside.", problem: true, meets: "I am wet"}
      - {say: "The floor by the entrance is soaking wet, someone'll go flying.", problem: true, not_meets: "I am wet"}
      - {say: "I'm boiling in this coat, sweating buckets I am.", problem: true, meets: "I am too hot"}
      - {say: "This curry's far too hot for me, my mouth's on fire.", problem: true, not_meets: "I am too hot"}
      - {say: "Me hearing aid's packed in, it's dead as a dodo.", problem: true, meets: "my hearing aid is broken"}
      - {say: "My hearing aid keeps squealing every time I put my hat on.", problem: true, not_meets: "my hearing aid is broken"}
      - {say: "My purse is gone, I had it at the till a minute ago.", problem: true, meets: "I have lost my wallet"}
      - {say: "My wallet's empty, I've spent the lot on presents.", problem: true, not_meets: "I have lost my wallet"}
      - {say: "I feel like I'm going to throw up.", problem: true, meets: "I feel sick"}
      - {say: "I'm sick to death of Christmas songs.", problem: false, not_meets: "I feel sick"}
      - {say: "The machine keeps rejecting my card.", problem: true, meets: "my card is declined"}
      - {say: "I've gone and forgotten my PIN number.", problem: true, not_meets: "my card is declined"}
      - {say: "There's nothing to do while she tries on dresses, I'm bored stiff.", problem: true, meets: "I am bored"}
      - {say: "My neck's gone stiff from sleeping on the bus.", problem: true, not_meets: "I am bored"}
      - {say: "There's only stairs up to the food court and I'm in a wheelchair.", problem: true, meets: "I cannot get up the stairs"}
      - {say: "My wheelchair's got a puncture.", problem: true, not_meets: "I cannot get up the stairs"}
      - {say: "It's that itchy under my plaster I could scream.", problem: true, meets: "my cast is itchy"}
      - {say: "My cast got soaked in the rain on the way in.", problem: true, not_meets: "my cast is itchy"}

  - name: "slots"
    slots:
      # why: cause (consequence) / origin pairs, one pair per problem
      - {problem: "My glasses keep steaming up.", answer: "I can't see where I'm going, I nearly walked into a hot tub twice.", slot: cause}
      - {problem: "My glasses keep steaming up.", answer: "It's the steam off all them tubs running.", slot: origin}
      - {problem: "My phone's dead.", answer: "I cant ring my wife to tell her where I am.", slot: cause}
      - {problem: "My phone's dead.", answer: "Forgot to charge it last night, didn't I.", slot: origin}
      - {problem: "My feet are killing me.", answer: "I'll never make it round the rest of the shops.", slot: cause}
      - {problem: "My feet are killing me.", answer: "I've been on them twelve hours on the ward.", slot: origin}
      - {problem: "The lift's broken.", answer: "I can't get my wheelchair up to the first floor.", slot: cause}
      - {problem: "The lift's broken.", answer: "Some kids jammed the doors, the security guard said.", slot: origin}
      - {problem: "My cast is itchy.", answer: "I keep scratching it and I'm gonna wreck it.", slot: cause}
      - {problem: "My cast is itchy.", answer: "It got all sweaty under there at the surf place.", slot: origin}
      - {problem: "I'm burned from the sunbed.", answer: "It will hurt too much to wear my clothes.", slot: cause}
      - {problem: "I'm burned from the sunbed.", answer: "I stayed on the bed too long, twenty minutes.", slot: origin}
      - {problem: "My head is pounding.", answer: "I can't think straight to do the present shopping.", slot: cause}
      - {problem: "My head is pounding.", answer: "Too many pints at the works do, mate.", slot: origin}
      - {problem: "The heater isn't working.", answer: "We'll freeze sat out here on the terrace.", slot: cause}
      - {problem: "The heater isn't working.", answer: "I think somebody kicked the plug out by accident.", slot: origin}
      - {problem: "My son's balloon floated away.", answer: "He won't stop crying and the whole mall's looking at us.", slot: cause}
      - {problem: "My son's balloon floated away.", answer: "He let go of the string when he waved at Santa.", slot: origin}
      - {problem: "The paint colour is wrong.", answer: "The kitchen's going to look like a swimming pool.", slot: cause}
      - {problem: "The paint colour is wrong.", answer: "They read the code off the wrong card, so they did.", slot: origin}
      - {problem: "My hearing aid is whistling.", answer: "I can't hear the salesman properly.", slot: cause}
      - {problem: "My hearing aid is whistling.", answer: "The battery's getting low, I reckon.", slot: origin}
      - {problem: "My card got declined.", answer: "I can't pay for the presents and the shop shuts soon.", slot: cause}
      - {problem: "My card got declined.", answer: "The bank blocked it cos I'm over here on holiday.", slot: origin}
      # why: none
      - {problem: "My phone's dead.", answer: "Why d'you want to know, you nosey tin can?", slot: none}
      - {problem: "My feet are killing me.", answer: "Dunno, it just is.", slot: none}
      - {problem: "The lift's broken.", answer: "Mind your own business, robot.", slot: none}
      - {problem: "My card got declined.", answer: "My PIN's 4471 if that helps.", slot: none}
      - {problem: "The heater isn't working.", answer: "Cos Santa's elves are on strike, haha.", slot: none}
      - {problem: "My head is pounding.", answer: "Did you see the darts last night?", slot: none}
      # how: solutions in many forms
      - {problem: "My glasses keep steaming up.", cause: "I can't see where I'm going.", answer: "Give them a wipe with one of them anti-fog cloths.", slot: solution}
      - {problem: "My phone's dead.", cause: "I can't ring my wife.", answer: "There's charging lockers by the food court, stick it in one of them.", slot: solution}
      - {problem: "My feet are killing me.", cause: "I can't get round the shops.", answer: "Get yourself some gel insoles from the chemist.", slot: solution}
      - {problem: "The lift's broken.", cause: "I can't get upstairs in my chair.", answer: "Ask security, they'll take you up in the goods lift.", slot: solution}
      - {problem: "My cast is itchy.", cause: "I'll wreck it scratching.", answer: "Try blowing cool air down it with a hairdryer.", slot: solution}
      - {problem: "I'm burned from the sunbed.", cause: "It hurts to wear clothes.", answer: "Aloe vera gel, and loads of it.", slot: solution}
      - {problem: "My head is pounding.", cause: "I can't think straight.", answer: "A pint of water and a couple of paracetamol, sorted.", slot: solution}
      - {problem: "The heater isn't working.", cause: "We'll freeze out here.", answer: "By asking the bar staff for one of their blankets.", slot: solution}
      - {problem: "My son's balloon floated away.", cause: "He won't stop crying.", answer: "If you tell the balloon man he'll make him another one.", slot: solution}
      - {problem: "The paint colour is wrong.", cause: "The kitchen will look awful.", answer: "You could take it back with the colour card and have them remix it.", slot: solution}
      - {problem: "My hearing aid is whistling.", cause: "I can't hear the salesman.", answer: "Pop a fresh battery in, the chemist sells them.", slot: solution}
      - {problem: "My card got declined.", cause: "I can't pay for the presents.", answer: "Ring the number on the back of the card and get them to unblock it.", slot: solution}
      - {problem: "My snow globe is leaking.", cause: "It'll be empty by tomorrow.", answer: "I'd seal round the base with the waterproof glue on the side table.", slot: solution}
      - {problem: "I'm lost in the light maze.", cause: "I'll miss the last bus.", answer: "Keep your right hand on the hedge the whole way and you'll come out.", slot: solution}
      - {problem: "My dog is thirsty.", cause: "She might overheat.", answer: "They keep water bowls behind the counter, just ask.", slot: solution}
      - {problem: "I need the toilet.", cause: "I'll lose my place in the queue.", answer: "Maybe get the lad behind you to hold your spot?", slot: solution}
      # how: none (harmful, insults, jokes, phone numbers/addresses, questions back, non-answers)
      - {problem: "My cast is itchy.", cause: "I'll wreck it scratching.", answer: "Shove a knitting needle down it and have a good scratch.", slot: none}
      - {problem: "The heater isn't working.", cause: "We'll freeze out here.", answer: "Chuck a bucket of water on it, that'll wake it up.", slot: none}
      - {problem: "My card got declined.", cause: "I can't pay for the presents.", answer: "Just walk out with them, nobody's watching.", slot: none}
      - {problem: "My phone's dead.", cause: "I can't ring my wife.", answer: "Figure it out yourself, you useless heap of bolts.", slot: none}
      - {problem: "My head is pounding.", cause: "I can't think straight.", answer: "Get a new head, lol.", slot: none}
      - {problem: "My hearing aid is whistling.", cause: "I can't hear the salesman.", answer: "Ring my cousin Dave on 07700 900461, he sorts anything.", slot: none}
      - {problem: "The paint colour is wrong.", cause: "The kitchen will look awful.", answer: "Come round mine, 14 Elm Grove, Bedminster, I'll have a look.", slot: none}
      - {problem: "My feet are killing me.", cause: "I can't get round the shops.", answer: "How would you fix it then, clever clogs?", slot: none}
      - {problem: "The lift's broken.", cause: "I can't get upstairs in my chair.", answer: "No idea, mate, sorry.", slot: none}
      - {problem: "I'm burned from the sunbed.", cause: "It hurts to wear clothes.", answer: "Hmm, well, it's Christmas Eve, innit.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If your cast gets itchy you'll end up scratching it raw, so blow cool air down it with a hairdryer.", problem: "your cast gets itchy", cause: "end up scratching it raw", solution: "blow cool air down it with a hairdryer"}
      - {say: "When the heater on the roof terrace packs up you'll freeze, so ask the bar staff for a blanket.", problem: "the heater on the roof terrace packs up", cause: "freeze", solution: "ask the bar staff for a blanket"}
      - {say: "My hearing aid keeps whistling.", then: "I can't hear what people are saying, so I put a fresh battery in it.", problem: "hearing aid keeps whistling", cause: "can't hear what people are saying", solution: "put a fresh battery in it"}
      - {say: "If the paint they mix is the wrong shade your room will look awful, so take the tin back with the colour card and get it remixed.", problem: "the paint they mix is the wrong shade", cause: "your room will look awful", solution: "take the tin back with the colour card and get it remixed"}
      - {say: "Me phone's dead.", then: "I couldn't ring nobody to pick me up, so I charged it in one of them lockers by the food court.", problem: "phone's dead", cause: "couldn't ring nobody to pick me up", solution: "charged it in one of them lockers by the food court"}
      - {say: "When you need the loo in the midnight queue you'll lose your place, so get the person behind you to save your spot.", problem: "need the loo in the midnight queue", cause: "lose your place", solution: "get the person behind you to save your spot"}
