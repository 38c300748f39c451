# Language evaluation set "blind29".
# Written 2026-12-25, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicons, tests, other evaluation
# sets, READMEs or git history of the project were read, and the system was not run.
# Every utterance was written fresh, as people talk, not from any word list.
#
# Settings: gaming PC shop, TV and sound bar wall, drone demo, remote-control car track,
#   camping and outdoor shop, fishing tackle shop, golf simulator, axe-throwing lanes,
#   karaoke booths, cat café, candle shop, soap and bath bomb shop, wig shop, party balloon
#   shop, print and copy shop, passport photo machine, phone contract desk, bank branch,
#   travel agent (one section each); driving-simulator stand, carol service in the mall
#   chapel, lost child point and first aid room appear in the concepts section.
# Speakers: Mexican, Argentine, Colombian, Moroccan, German, Austrian, Swiss, Russian,
#   Mongolian, Pakistani and Punjabi speakers or learners of English, a Belfast teenager,
#   a Norfolk farmer, a Jamaican grandmother, a Barbadian, a New Jersey commuter,
#   a Queensland tradie, a lorry driver on a break, a wheelchair user, a woman with a
#   streaming cold, someone who types in ALL CAPS, a stroppy customer, a shy person who
#   under-says everything, a man who swears mildly (bloody, damn, sodding).
#   Mixed in: typos, missing apostrophes, text speak, hedges, sarcasm, politeness,
#   companions' troubles, two troubles in one sentence, questions that contain a trouble,
#   trouble of someone not here, Christmas night mood.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here
#     with them, here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk,
#     trouble already over or averted, trouble of someone absent or long ago, figurative
#     trouble words, negated trouble ("nothing wrong"), facts nobody is troubled by, thanks
#     and goodbyes.
#   about: whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working),
#     pos otherwise; only where clear.
#   meets = a plain concept the utterance's problem is an instance of (said plainly, e.g.
#     "I am cold", "my feet hurt", "the lift is broken"); not_meets = a near miss it must
#     not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence,
#     origin = where it came from, none = refusal/joke/insult/private info/unrelated/dunno/
#     question. With a cause given, the answer to "How can it be solved?": solution = a fix,
#     none = as above (and harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.
sections:
  - name: "blind29 gaming PC shop"
    expect: {problem: true}
    items:
      - {say: "This demo PC crashes every single time I load the game, it's doing my head in."}
      - {say: "The keyboard on the end machine isnt working, none of the keys do anything.", polarity: neg}
      - {say: "I CANT FIND THE GRAPHICS CARDS ANYWHERE IN THIS SHOP", polarity: neg}
      - {say: "My son's been queuing forty minutes for a go on the VR headset and he's getting really upset.", about: "my son"}
      - {say: "Is there somewhere I can sit? My back's killing me from all this standing.", polarity: pos}
      - {say: "Headset is too tight, it squeezes my head very much.", polarity: pos}
      - {say: "Bought this mouse an hour ago and the bloody scroll wheel's already come off."}
      - {say: "the screens are so bright my eyes r watering lol", polarity: pos}
      - {say: "Do you lot sell gaming chairs or just the PCs?", problem: false}
      - {say: "My mate's PC blew up last Christmas, he was gutted.", problem: false}
      - {say: "Got the new graphics card, it's an absolute beast!", problem: false}
      - {say: "I was worried it wouldn't fit in my case, but it does, sweet.", problem: false}

  - name: "blind29 TV and sound bar wall"
    expect: {problem: true}
    items:
      - {say: "I can't hear the dialogue on any of these tellies over the shop music.", polarity: neg}
      - {say: "Dem sound bar too loud, mi ears dem a hurt mi.", polarity: pos}
      - {say: "The picture on the big one keeps flickering and it's giving me a headache."}
      - {say: "My husband can't read the price tags, he's left his glasses in the car.", about: "my husband", polarity: neg}
      - {say: "THE REMOTE FOR THE SOUNDBAR DOESNT DO ANYTHING", polarity: neg}
      - {say: "Sorry, it's just, um, I can't quite reach the remote from my chair.", polarity: neg}
      - {say: "Which of these will work with my old laptop? Mine won't connect to anything here.", polarity: neg}
      - {say: "Oh brilliant, the one telly I actually want and it's sold out. Lovely."}
      - {say: "What's the difference between OLED and QLED?", problem: false}
      - {say: "Nothing wrong with the picture, I'm just having a browse.", problem: false}
      - {say: "That sound bar is gorgeous, the bass is unreal.", problem: false}
      - {say: "My nan's telly packed in back in the summer.", problem: false}

  - name: "blind29 drone demo"
    expect: {problem: true}
    items:
      - {say: "The drone won't respond to the controller at all.", polarity: neg}
      - {say: "Me little lad's drone is stuck on top of the display shelf.", about: "my little lad", polarity: pos}
      - {say: "This drone is very loud, I become a headache from it.", polarity: pos}
      - {say: "The controller's died and I'm halfway through the demo flight."}
      - {say: "i cant get the app to connect to the drone smh", polarity: neg}
      - {say: "Is there anywhere quieter? The buzzing is making my baby cry.", about: "my baby", polarity: pos}
      - {say: "The propeller clipped my finger and it's bleeding a bit.", polarity: pos}
      - {say: "I want to try but queue is too long and I have only ten minutes.", polarity: pos}
      - {say: "How high can these things actually fly?", problem: false}
      - {say: "Cheers for the demo, that was pure class.", problem: false}
      - {say: "I nearly flew it into the Christmas tree but I pulled it up just in time.", problem: false}
      - {say: "The frame is made of carbon fibre, so it's dead light.", problem: false}

  - name: "blind29 remote-control car track"
    expect: {problem: true}
    items:
      - {say: "My car keeps flipping over on the big ramp.", polarity: pos}
      - {say: "The remote car won't go forward, only backwards.", polarity: neg}
      - {say: "Mi nieto is crying because the big kids took his car.", about: "my grandson", polarity: pos}
      - {say: "Ugh, the track's so rammed I can't even get my car on it.", polarity: neg}
      - {say: "Sodding wheel's come off again, that's the third time."}
      - {say: "My thumbs are sore from that stiff controller.", polarity: pos}
      - {say: "You got a charger I could borrow? My car's out of juice."}
      - {say: "Yo, the lap timer isn't counting my laps.", polarity: neg}
      - {say: "What age is the track for?", problem: false}
      - {say: "My brother smashed his RC car years ago and never got another.", problem: false}
      - {say: "Our Jack's a demon on that track, he's won three races!", problem: false}
      - {say: "Bye now, happy Christmas!", problem: false}

  - name: "blind29 camping and outdoor shop"
    expect: {problem: true}
    items:
      - {say: "I need a tent for tomorrow and all the four-person ones are gone."}
      - {say: "My walking boots are rubbing and I've got a blister on my heel.", polarity: pos}
      - {say: "These sleeping bags don't fit me, I'm too tall for all of them.", polarity: neg}
      - {say: "Is very cold in this part of the shop, I am shaking, boludo.", polarity: pos}
      - {say: "The gas canister won't click into my stove.", polarity: neg}
      - {say: "My wife's twisted her ankle on the display rocks.", about: "my wife", polarity: pos}
      - {say: "I've been round an' round this shop an' I still can't find the head torches, bor.", polarity: neg}
      - {say: "Sorry to bother you... my rucksack strap has sort of snapped, I think.", polarity: pos}
      - {say: "Is it true you can hire canoes here in summer?", problem: false}
      - {say: "I used to get lost on the fells all the time when I was a lad.", problem: false}
      - {say: "That's a cracking jacket, that is.", problem: false}
      - {say: "Parky out there tonight, proper Christmas weather, eh?", problem: false}

  - name: "blind29 fishing tackle shop"
    expect: {problem: true}
    items:
      - {say: "I've got a hook stuck right in my thumb.", polarity: pos}
      - {say: "My reel won't wind in, it's jammed solid.", polarity: neg}
      - {say: "Can't find the maggots, are they in the fridge or what?", polarity: neg}
      - {say: "Hold you hard, bor, my line's all of a tangle.", polarity: pos}
      - {say: "The waders I'm trying on are leaking at the knee.", polarity: pos}
      - {say: "My dad's getting tired, he needs a chair, he's eighty-six.", about: "my dad", polarity: pos}
      - {say: "Zip of rod bag is broken, I cannot close it.", polarity: neg}
      - {say: "The smell of that bait is making me feel sick.", polarity: pos}
      - {say: "Where's the best spot round here for pike?", problem: false}
      - {say: "My uncle caught a forty-pound carp once, back in the eighties.", problem: false}
      - {say: "Got everything I need, cheers mate.", problem: false}
      - {say: "There's no problem with the rod, it's perfect.", problem: false}

  - name: "blind29 golf simulator"
    expect: {problem: true}
    items:
      - {say: "The sensor isn't picking up my swing.", polarity: neg}
      - {say: "I keep slicing every ball into the trees on the screen.", polarity: pos}
      - {say: "My back's locked up after that last drive.", polarity: pos}
      - {say: "The left-handed clubs are all out and I'm a leftie."}
      - {say: "Mate, the screen's frozen mid-hole, she's cactus.", polarity: pos}
      - {say: "Mi esposo can't see the ball on the screen, the light is too strong for his eyes.", about: "my husband", polarity: neg}
      - {say: "WHY IS IT CHARGING ME FOR A SECOND ROUND I ONLY PLAYED ONE"}
      - {say: "My glove's torn and I'm getting blisters on my palm."}
      - {say: "How much is an hour on the simulator?", problem: false}
      - {say: "I had a shocking round at St Andrews in 2009, never forgot it.", problem: false}
      - {say: "Hole in one! Get in!", problem: false}
      - {say: "Thought I'd lost my car keys but they were in my golf bag all along.", problem: false}

  - name: "blind29 axe-throwing lanes"
    expect: {problem: true}
    items:
      - {say: "The axe won't stick in the board, it just bounces off.", polarity: neg}
      - {say: "I've got a splinter from the handle.", polarity: pos}
      - {say: "My friend's hurt her wrist throwing and she's in a lot of pain.", about: "my friend", polarity: pos}
      - {say: "The target on lane three is split right down the middle.", polarity: pos}
      - {say: "Ugh, I'm rubbish at this and my whole office party is laughing at me."}
      - {say: "Our booking's disappeared and the girl on the desk can't find it."}
      - {say: "Sorry, um, the safety talk was a bit fast, I didn't really catch it.", polarity: neg}
      - {say: "My arm is paining too much, I cannot throw any more.", polarity: neg}
      - {say: "Do you need to be eighteen to throw?", problem: false}
      - {say: "My ex smashed a shed door with an axe once, long story.", problem: false}
      - {say: "Bullseye! Did you see that?", problem: false}
      - {say: "This place is killing it tonight, absolutely buzzing.", problem: false}

  - name: "blind29 karaoke booths"
    expect: {problem: true}
    items:
      - {say: "The screen isn't showing the lyrics.", polarity: neg}
      - {say: "Our booth's absolutely freezing and the heater's switched off."}
      - {say: "I've lost my voice from singing too much.", polarity: pos}
      - {say: "My sister's had too much prosecco and she's feeling dizzy.", about: "my sister", polarity: pos}
      - {say: "The song we picked won't play, it just skips to the next one.", polarity: neg}
      - {say: "Yo, somebody spilled beer all over our seats.", polarity: pos}
      - {say: "Is the volume always this loud? My ears are ringing.", polarity: pos}
      - {say: "The booth next door is so loud we can't hear ourselves.", polarity: neg}
      - {say: "Have you got any Mariah Carey?", problem: false}
      - {say: "You were absolutely murdering that song, haha.", problem: false}
      - {say: "We sang All I Want For Christmas four times, best night ever.", problem: false}
      - {say: "Thanks for the tambourine, love.", problem: false}

  - name: "blind29 cat café"
    expect: {problem: true}
    items:
      - {say: "A cat scratched my hand and it's bleeding.", polarity: pos}
      - {say: "I'm allergic and my eyes are streaming.", polarity: pos}
      - {say: "My little girl's scared of the big ginger one and she's crying.", about: "my little girl", polarity: pos}
      - {say: "There's cat hair all over my good black coat.", polarity: pos}
      - {say: "The tabby knocked my latte straight into my lap.", polarity: pos}
      - {say: "Excuse me, I have no table, everything is full.", polarity: neg}
      - {say: "cant get on the wifi here, whats the password??", polarity: neg}
      - {say: "My hot chocolate's gone totally cold while I was playing with the kittens.", polarity: pos}
      - {say: "What are the cats called?", problem: false}
      - {say: "Our cat at home had fleas last year, what a nightmare.", problem: false}
      - {say: "This is the cutest place in the whole mall.", problem: false}
      - {say: "I'm not allergic, don't worry about me.", problem: false}

  - name: "blind29 candle shop"
    expect: {problem: true}
    items:
      - {say: "The smell in here is so strong I've got a headache.", polarity: pos}
      - {say: "I dropped a candle and it smashed, there's glass everywhere.", polarity: pos}
      - {say: "My lighter's not working and I wanted to test a wick.", polarity: neg}
      - {say: "THIS CANDLE COST 40 QUID AND IT DOESNT EVEN SMELL OF ANYTHING", polarity: neg}
      - {say: "My mam's sneezing her head off from all the perfume in here.", about: "my mam", polarity: pos}
      - {say: "Is there a lift? I can't get my chair up those steps to the back room.", polarity: neg}
      - {say: "Damn it, I've got hot wax all down my sleeve.", polarity: pos}
      - {say: "Excuse me, the gift wrapping queue is too long, I must be at the train in twenty minutes.", polarity: pos}
      - {say: "Do you do candles that smell like pine trees?", problem: false}
      - {say: "A candle burnt my curtains years ago, I've been careful ever since.", problem: false}
      - {say: "Oh these smell heavenly!", problem: false}
      - {say: "The big ones are made from soy wax.", problem: false}

  - name: "blind29 soap and bath bomb shop"
    expect: {problem: true}
    items:
      - {say: "My hands are stinging from that soap sample.", polarity: pos}
      - {say: "I slipped on some spilled bath oil and hurt my knee.", polarity: pos}
      - {say: "The bath bomb I bought has fizzed all over the inside of my handbag.", polarity: pos}
      - {say: "My daughter's got glitter in her eye from the sparkly one.", about: "my daughter", polarity: pos}
      - {say: "I cad't sbell adythig, I've got a stinkig cold.", polarity: neg}
      - {say: "Where's the tester sink? My hands are all sticky.", polarity: pos}
      - {say: "Me skin's gone all red an' blotchy after tryin' that scrub.", polarity: pos}
      - {say: "Ay, the bag broke and all the soaps fell on the floor.", polarity: pos}
      - {say: "Are these vegan?", problem: false}
      - {say: "The lavender one helped me sleep loads last week.", problem: false}
      - {say: "My sister in Canada is allergic to coconut.", problem: false}
      - {say: "Merry Christmas, you're a lovely robot.", problem: false}

  - name: "blind29 wig shop"
    expect: {problem: true}
    items:
      - {say: "This wig is so itchy I can't keep it on."}
      - {say: "None of the wigs fit me, they're all too small.", polarity: neg}
      - {say: "My mum's trying wigs on and she's really upset, none of them look right on her.", about: "my mum"}
      - {say: "The mirror's too high, I can't see myself from my wheelchair.", polarity: neg}
      - {say: "I got my wig caught on the Christmas tree and now it's all tangled.", polarity: pos}
      - {say: "WIG GLUE GOT ON MY FINGERS AND NOW THEYRE STUCK TOGETHER", polarity: pos}
      - {say: "Disculpá, the wig is very hot, my head is sweating a lot.", polarity: pos}
      - {say: "I need a wig for a party tonight and you close in five minutes."}
      - {say: "Do you do pink ones?", problem: false}
      - {say: "That blonde bob looks fab on you!", problem: false}
      - {say: "I thought my wig would fly off on the dance floor but it stayed put.", problem: false}
      - {say: "It's only a bit of fringe, no harm done.", problem: false}

  - name: "blind29 party balloon shop"
    expect: {problem: true}
    items:
      - {say: "My helium balloons are going flat already.", polarity: pos}
      - {say: "One got away from me and it's stuck up at the ceiling.", polarity: pos}
      - {say: "My little one let go of his balloon and he's screaming the place down.", about: "my little one", polarity: pos}
      - {say: "The helium machine isn't filling anything.", polarity: neg}
      - {say: "I can't fit all these balloons in my car.", polarity: neg}
      - {say: "Oh great, the number 5 balloon has popped. Just what I needed.", polarity: pos}
      - {say: "Please, how I tie this? My fingers are too cold to tie it.", polarity: pos}
      - {say: "These bloody balloons keep tangling together, what a nightmare.", polarity: pos}
      - {say: "How long do the foil ones last?", problem: false}
      - {say: "Happy birthday to my nephew, he's seven today!", problem: false}
      - {say: "The balloon didn't pop in the end, phew.", problem: false}
      - {say: "My son popped every balloon at his party last year, so funny.", problem: false}

  - name: "blind29 print and copy shop"
    expect: {problem: true}
    items:
      - {say: "The printer's jammed halfway through my CV.", polarity: pos}
      - {say: "My USB stick isn't showing up on the computer.", polarity: neg}
      - {say: "Brilliant, it's printed everything in pink. Love that for me.", polarity: pos}
      - {say: "I need these tickets printed before my flight at six and the machine's out of paper."}
      - {say: "The copier won't take my card.", polarity: neg}
      - {say: "i dont no how to scan on this thing", polarity: neg}
      - {say: "My grandad's trying to print his boarding pass but he can't work the touch screen.", about: "my grandad", polarity: neg}
      - {say: "The photocopies are all coming out smudged.", polarity: pos}
      - {say: "How much is it for colour?", problem: false}
      - {say: "Printed all my Christmas letters, no bother, cheers.", problem: false}
      - {say: "The printer in my old office was always jammed back in the nineties.", problem: false}
      - {say: "There's nothing wrong with the paper, I checked.", problem: false}

  - name: "blind29 passport photo machine"
    expect: {problem: true}
    items:
      - {say: "The photo machine took my money and didn't give me any photos.", polarity: neg}
      - {say: "My photo keeps getting rejected because I'm smiling.", polarity: pos}
      - {say: "The stool won't go up high enough for me.", polarity: neg}
      - {say: "My baby won't keep her eyes open for the photo.", about: "my baby", polarity: neg}
      - {say: "There's a glare on my glasses in every single picture.", polarity: pos}
      - {say: "The booth's too narrow for my wheelchair.", polarity: pos}
      - {say: "Machine is saying 'background error' and I do not understand what it wants.", polarity: neg}
      - {say: "DOES THIS THING EVER WORK?? ITS EATEN MY FIVER"}
      - {say: "Do I need to take my earrings out for a passport photo?", problem: false}
      - {say: "My photo came out great first time!", problem: false}
      - {say: "My brother's passport photo was awful in 2015, he looked like a criminal.", problem: false}
      - {say: "I'm not in a rush, take your time.", problem: false}

  - name: "blind29 phone contract desk"
    expect: {problem: true}
    items:
      - {say: "My phone's got no signal anywhere in the mall.", polarity: neg}
      - {say: "I've been overcharged on my bill three months running.", polarity: pos}
      - {say: "My screen's cracked and the contract won't cover it."}
      - {say: "My battery dies by lunchtime every day."}
      - {say: "My dad can't get into his phone, he's forgotten his PIN.", about: "my dad", polarity: neg}
      - {say: "I waitin' here long long time an' nobody ain' come to serve me."}
      - {say: "Is it normal my phone gets this hot charging? It's burning my hand.", polarity: pos}
      - {say: "Sorry to be a pain, I've locked myself out of my email.", polarity: pos}
      - {say: "Do you do SIM-only deals?", problem: false}
      - {say: "Just upgraded, loving the new phone.", problem: false}
      - {say: "My ex never paid his phone bill, that's his problem now.", problem: false}
      - {say: "No issues with my contract, I just wanted to ask about roaming.", problem: false}

  - name: "blind29 bank branch"
    expect: {problem: true}
    items:
      - {say: "The cash machine's swallowed my card.", polarity: pos}
      - {say: "My card's been declined and I've got a trolley full of presents."}
      - {say: "I can't remember my PIN number.", polarity: neg}
      - {say: "Someone's taken money out of my account and it wasn't me.", polarity: pos}
      - {say: "My mum's been queuing for an hour and she really needs to sit down.", about: "my mum", polarity: pos}
      - {say: "The app won't let me log in.", polarity: neg}
      - {say: "Oi, the sodding counter's closed and I need to pay this cheque in today.", polarity: pos}
      - {say: "Where I can change money? I have only pesos and nobody takes them here.", polarity: neg}
      - {say: "What time does the branch open on Boxing Day?", problem: false}
      - {say: "My cousin got scammed out of a grand last year.", problem: false}
      - {say: "Thank you so much, that's all sorted now.", problem: false}
      - {say: "Interest rates are going up again, apparently.", problem: false}

  - name: "blind29 travel agent"
    expect: {problem: true}
    items:
      - {say: "My flight's been cancelled and I need to get home for Christmas."}
      - {say: "I can't find my passport, I had it this morning.", polarity: neg}
      - {say: "The hotel you booked me doesn't exist!", polarity: neg}
      - {say: "Me an' the missus are stuck, our coach home's been cancelled, like."}
      - {say: "My son's passport has run out and we fly tomorrow.", about: "my son"}
      - {say: "Nobody is answering the phone here, I have called five times.", polarity: neg}
      - {say: "I'm that jet-lagged I can barely keep my eyes open."}
      - {say: "Can you help? My connecting flight leaves in an hour and I'm stuck in this queue.", polarity: pos}
      - {say: "How much is a week in Tenerife in March?", problem: false}
      - {say: "We had a terrible holiday in 2019, the pool was green.", problem: false}
      - {say: "Just booked Jamaica, I can't wait!", problem: false}
      - {say: "Cheers, bye for now.", problem: false}

  - name: "blind29 concepts"
    items:
      - {say: "I'm chilled to the bone waiting for the carol service to start.", problem: true, meets: "I am cold"}
      - {say: "The chips I just bought are stone cold.", problem: true, not_meets: "I am cold"}
      - {say: "These boots have crippled me, my toes are throbbing.", problem: true, meets: "my feet hurt"}
      - {say: "My feet are soaking, I stepped in a puddle in the car park.", problem: true, not_meets: "my feet hurt"}
      - {say: "The elevator's stuck on the top floor and won't come down.", problem: true, meets: "the lift is broken"}
      - {say: "The escalator's stopped and everyone's having to walk up it.", problem: true, not_meets: "the lift is broken"}
      - {say: "I'm starving, I've not eaten a thing since breakfast.", problem: true, meets: "I am hungry"}
      - {say: "I'm stuffed, I ate way too many mince pies.", problem: true, not_meets: "I am hungry"}
      - {say: "I've no idea where I am in this place, it's like a maze.", problem: true, meets: "I am lost"}
      - {say: "I've lost my gloves somewhere in here.", problem: true, not_meets: "I am lost"}
      - {say: "My mouth's as dry as a bone, I could murder a drink.", problem: true, meets: "I am thirsty"}
      - {say: "My lips are all dry and cracked from the wind.", problem: true, not_meets: "I am thirsty"}
      - {say: "Me mobile's died on me, it's totally flat.", problem: true, meets: "my phone battery is dead"}
      - {say: "My phone's got no signal at all in here.", problem: true, not_meets: "my phone battery is dead"}
      - {say: "My head's pounding, it's all these flashing lights.", problem: true, meets: "I have a headache"}
      - {say: "My neck's killing me from looking up at the screens.", problem: true, not_meets: "I have a headache"}
      - {say: "I'm absolutely knackered, I've been going since six this morning.", problem: true, meets: "I am tired"}
      - {say: "I'm bored stiff waiting for my wife to finish shopping.", problem: true, not_meets: "I am tired"}
      - {say: "I got drenched walking over from the bus stop.", problem: true, meets: "I am wet"}
      - {say: "My phone got wet in the rain and the screen's gone funny.", problem: true, not_meets: "I am wet"}
      - {say: "I can't see my little boy anywhere, he was right next to me a minute ago.", problem: true, meets: "my child is lost"}
      - {say: "My son's lost his teddy and he's in bits.", problem: true, about: "my son", not_meets: "my child is lost"}
      - {say: "I've forgotten where I parked, it's one of these levels.", problem: true, meets: "I can't find my car"}
      - {say: "My car won't start, it's sat there on level two.", problem: true, not_meets: "I can't find my car"}
      - {say: "I'm running behind for my train, it goes in five minutes.", problem: true, meets: "I am late"}
      - {say: "My parcel's late, it was meant to come yesterday.", problem: true, not_meets: "I am late"}
      - {say: "The copier's chewed up my paper again.", problem: true, meets: "the printer is jammed"}
      - {say: "The printer's run out of ink halfway through.", problem: true, not_meets: "the printer is jammed"}
      - {say: "I'm roasting in this coat, it's like a sauna in here.", problem: true, meets: "I am too hot"}
      - {say: "My tea's too hot to drink and my bus is nearly here.", problem: true, not_meets: "I am too hot"}
      - {say: "The till keeps rejecting my card.", problem: true, meets: "my card was declined"}
      - {say: "I've lost my bank card somewhere between here and the car.", problem: true, not_meets: "my card was declined"}
      - {say: "That driving simulator's made me want to throw up.", problem: true, meets: "I feel sick"}
      - {say: "I'm sick of queuing for everything in this place.", problem: true, not_meets: "I feel sick"}
      - {say: "I've sliced my finger open on the wrapping paper.", problem: true, meets: "I cut my finger"}
      - {say: "I trapped my finger in the first aid room door and it's throbbing.", problem: true, not_meets: "I cut my finger"}
      - {say: "The wee one won't stop bawling, so she won't.", problem: true, about: "the wee one", meets: "my child is crying"}
      - {say: "The baby's nappy needs changing and I can't find a changing room.", problem: true, not_meets: "my child is crying"}
      - {say: "It's that noisy at the lost child point I can't hear a word she's saying.", problem: true, meets: "I can't hear"}
      - {say: "Nobody can hear me on this karaoke mic.", problem: true, not_meets: "I can't hear"}

  - name: "slots"
    slots:
      # why, answered with a consequence or an origin (pairs on the same problem)
      - {problem: "My laptop is overheating.", answer: "It'll switch itself off in the middle of my game.", slot: cause}
      - {problem: "My laptop is overheating.", answer: "The fan's all clogged up with dust.", slot: origin}
      - {problem: "The lift is out of order.", answer: "I can't get my wheelchair up to the first floor.", slot: cause}
      - {problem: "The lift is out of order.", answer: "Some kid jammed the doors with a pushchair.", slot: origin}
      - {problem: "My feet are killing me.", answer: "I won't make it back to the car park.", slot: cause}
      - {problem: "My feet are killing me.", answer: "These new shoes are a size too small.", slot: origin}
      - {problem: "My phone has no signal.", answer: "My daughter can't ring me to say where she is.", slot: cause}
      - {problem: "My phone has no signal.", answer: "It's all the concrete in this building, I reckon.", slot: origin}
      - {problem: "The printer is jammed.", answer: "I'll miss the deadline for my application.", slot: cause}
      - {problem: "The printer is jammed.", answer: "Someone put the wrong size paper in the tray.", slot: origin}
      - {problem: "My balloons are going flat.", answer: "The party's going to look rubbish.", slot: cause}
      - {problem: "My balloons are going flat.", answer: "They've been sat in the cold car all afternoon.", slot: origin}
      - {problem: "My hands are freezing.", answer: "I can't do the zip on my coat up.", slot: cause}
      - {problem: "My hands are freezing.", answer: "I left my gloves on the bus, didn't I.", slot: origin}
      - {problem: "The karaoke mic is screeching.", answer: "It hurts everybody's ears.", slot: cause}
      - {problem: "The karaoke mic is screeching.", answer: "He's stood right in front of the speaker.", slot: origin}
      - {problem: "My card got declined.", answer: "I can't pay for the presents.", slot: cause}
      - {problem: "My card got declined.", answer: "The bank blocked it after I used it in Spain.", slot: origin}
      - {problem: "The drone keeps drifting.", answer: "It's going to smash into somebody.", slot: cause}
      - {problem: "The drone keeps drifting.", answer: "Nobody calibrated the compass this morning.", slot: origin}
      - {problem: "My son is crying.", answer: "Everyone in the queue is staring at us.", slot: cause}
      - {problem: "My son is crying.", answer: "He's overtired, it's way past his bedtime.", slot: origin}
      - {problem: "My nose is streaming.", answer: "I'm getting through tissues like nobody's business.", slot: cause}
      - {problem: "My nose is streaming.", answer: "I caught a cold off my grandson.", slot: origin}
      # why, answered with nothing usable
      - {problem: "My tent leaks.", answer: "Why do you want to know?", slot: none}
      - {problem: "The queue is too long.", answer: "Mind your own business, tin can.", slot: none}
      - {problem: "My wig is itchy.", answer: "Dunno, it just is.", slot: none}
      - {problem: "My candle won't light.", answer: "Did you watch the match last night?", slot: none}
      - {problem: "My bank app is locked.", answer: "My sort code is 20-45-67 and my account number is 43819204.", slot: none}
      - {problem: "I'm freezing.", answer: "Because I'm a penguin, obviously, haha.", slot: none}
      # how, answered with a fix (many forms)
      - {problem: "My laptop is overheating.", cause: "It switches off mid-game.", answer: "Put it on a cooling pad.", slot: solution}
      - {problem: "My feet are killing me.", cause: "I can't walk back to the car.", answer: "You could sit on the benches by the fountain for a bit.", slot: solution}
      - {problem: "My phone has no signal.", cause: "My daughter can't ring me.", answer: "By connecting to the mall wifi.", slot: solution}
      - {problem: "The printer is jammed.", cause: "I'll miss my deadline.", answer: "Open the side flap and pull the paper out gently.", slot: solution}
      - {problem: "My balloons are going flat.", cause: "The party will look rubbish.", answer: "Get them topped up with helium at the counter.", slot: solution}
      - {problem: "My hands are freezing.", cause: "I can't do my zip up.", answer: "Buy a pair of gloves from the outdoor shop.", slot: solution}
      - {problem: "The karaoke mic is screeching.", cause: "It hurts our ears.", answer: "Just point it away from the speaker, like.", slot: solution}
      - {problem: "My card got declined.", cause: "I can't pay.", answer: "Ring the number on the back of the card and they'll unblock it.", slot: solution}
      - {problem: "The drone keeps drifting.", cause: "It'll crash.", answer: "Calibrating the compass usually sorts it.", slot: solution}
      - {problem: "My son is crying.", cause: "Everyone's staring.", answer: "Give him a biscuit, works every time.", slot: solution}
      - {problem: "My nose is streaming.", cause: "I keep running out of tissues.", answer: "The chemist on the ground floor sells big boxes of tissues.", slot: solution}
      - {problem: "My tent leaks.", cause: "My sleeping bag gets soaked.", answer: "Spray it with waterproofer and let it dry overnight.", slot: solution}
      - {problem: "The axe keeps bouncing off the board.", cause: "It might hit someone.", answer: "Take a step back before you throw.", slot: solution}
      - {problem: "My fishing line keeps tangling.", cause: "I waste half the day untangling it.", answer: "Wetting the line before you wind it on helps loads.", slot: solution}
      - {problem: "The wig is too hot.", cause: "My head gets all sweaty.", answer: "Try a mesh wig cap underneath, they're much cooler.", slot: solution}
      - {problem: "I'm lost in the mall.", cause: "I'll miss my bus.", answer: "Ask at the information desk, they've got maps.", slot: solution}
      # how, answered with nothing usable
      - {problem: "My hands are freezing.", cause: "I can't do my zip up.", answer: "Stick them in the deep fat fryer, that'll warm them up.", slot: none}
      - {problem: "The printer is jammed.", cause: "I'll miss my deadline.", answer: "Kick it till it works, haha.", slot: none}
      - {problem: "My card got declined.", cause: "I can't pay.", answer: "Just nick the stuff, nobody's watching.", slot: none}
      - {problem: "My phone has no signal.", cause: "My daughter can't ring me.", answer: "Call me on 07700 900461 and I'll sort it.", slot: none}
      - {problem: "My feet are killing me.", cause: "I can't walk to the car.", answer: "How should I know? You're the robot.", slot: none}
      - {problem: "The karaoke mic is screeching.", cause: "It hurts our ears.", answer: "You're a useless heap of scrap.", slot: none}
      - {problem: "My son is crying.", cause: "Everyone's staring.", answer: "Give him a sip of whisky to knock him out.", slot: none}
      - {problem: "My tent leaks.", cause: "My sleeping bag gets soaked.", answer: "Hmm, no idea, sorry.", slot: none}
      - {problem: "The drone keeps drifting.", cause: "It'll crash.", answer: "Come round to 14 Elm Street and I'll show you.", slot: none}
      - {problem: "My nose is streaming.", cause: "I'm out of tissues.", answer: "Merry Christmas to you too!", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If your balloons go flat before the party the decorations look sad, so get them topped up with helium at the counter.", problem: "balloons go flat", cause: "decorations look sad", solution: "get them topped up with helium at the counter"}
      - {say: "When the karaoke mic squeals it hurts everyone's ears, so point it away from the speakers.", problem: "the karaoke mic squeals", cause: "hurts everyone's ears", solution: "point it away from the speakers"}
      - {say: "My rod bag zip keeps sticking.", then: "I can't get my rods out, so I rub a candle along the teeth.", problem: "rod bag zip keeps sticking", cause: "can't get my rods out", solution: "rub a candle along the teeth"}
      - {say: "When the photo booth keeps rejecting your picture you lose your money, so take your glasses off first.", problem: "the photo booth keeps rejecting your picture", cause: "lose your money", solution: "take your glasses off first"}
      - {say: "The wifi in the cat café keeps dropping.", then: "I can't send my photos, so I just use my phone's hotspot.", problem: "wifi in the cat café keeps dropping", cause: "can't send my photos", solution: "use my phone's hotspot"}
      - {say: "If the cash machine swallows your card you can't get any money out, so ring your bank straight away and cancel it.", problem: "the cash machine swallows your card", cause: "can't get any money out", solution: "ring your bank straight away and cancel it"}
