# Language evaluation set "blind21".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicons, tests, other evaluation sets,
# READMEs or git history of the project were read, and the system was not run.
# Every utterance was written freehand, as people talk, not from any word list.
# Settings: pop-up museum of toys, planetarium dome show, pick and mix sweets, greetings card shop,
#   indoor mini golf, food bank collection point, candle-making workshop, tailor, Christmas jumper
#   shop, last-minute gift returns desk, turkey and ham pre-order counter at the food hall, nativity
#   play on the atrium stage, Santa's reindeer petting pen, ice sculpture display, outdoor ice slide,
#   gingerbread house workshop, mall chapel carol service, taxi app pickup point, cash machine.
# Speakers: Essex, Cumbrian, Lancashire, South African, Australian, Canadian, Hong Kong English,
#   Russian, Arabic and Somali learners of English, an elderly man with his wife who has dementia,
#   a paid carer, a child of eight, a shift worker on a break, a nervous first-time visitor,
#   a pregnant woman. Mood: Christmas Eve shopping.
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with them,
#                    here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words, negated trouble ("nothing wrong"), facts nobody is troubled by,
#                    thanks and goodbyes.
#   about:    whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working),
#             pos otherwise; only where clear.
#   meets = a plain concept the utterance's problem is an instance of (said plainly, e.g. "I am cold",
#           "my feet hurt", "the lift is broken"); not_meets = a near miss it must not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence, origin = where it
#          came from, none = refusal/joke/insult/private info/unrelated/dunno/question. With a cause
#          given, the answer to "How can it be solved?": solution = a fix, none = as above (and
#          harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.
sections:
  - name: "blind21 pop-up museum of toys"
    expect: {problem: true}
    items:
      - {say: "I've gone and left me reading glasses somewhere in here and now I can't read none of the little signs, innit."}
      - {say: "My wife keeps wandering off towards the exit, she's got dementia, and I can't keep up with her.", about: "my wife"}
      - {say: "Me feet are killing me, I've been stood looking at these Action Men for an hour.", polarity: pos}
      - {say: "The lift up to the tin toy room isn't working and I can't do stairs with my knee.", polarity: neg}
      - {say: "My boy's crying his eyes out cos they won't let him touch the Scalextric.", about: "my boy"}
      - {say: "It's proper boiling in here, I'm sweating buckets in me coat.", polarity: pos}
      - {say: "This audio guide thing won't play nothing, it just hisses at me.", polarity: neg}
      - {say: "I can't find the way out of this bit, every room looks the same.", polarity: neg}
      - {say: "Oh my days, I had that exact Spirograph when I was a kid!", problem: false}
      - {say: "How much is it to get in for a family of four?", problem: false}
      - {say: "My nan used to go mad when we left Lego on the stairs, years ago that was.", problem: false}
      - {say: "No worries, we found the toilets in the end, ta.", problem: false}

  - name: "blind21 planetarium dome show"
    expect: {problem: true}
    items:
      - {say: "Ah'm reet dizzy lying back under this dome, the whole room's spinning.", polarity: pos}
      - {say: "I can't see owt from this seat, there's a great big pillar in the way.", polarity: neg}
      - {say: "Me neck's stiff as a board from looking straight up.", polarity: pos}
      - {say: "Sorry, um, I don't really know where I'm meant to sit, my ticket hasn't got a seat number on it?"}
      - {say: "The headphones they gave me aren't working, I can't hear the narrator at all.", polarity: neg}
      - {say: "My husband's feeling sick from the moving stars, he's gone a bit green.", about: "my husband"}
      - {say: "It's that dark in here I've dropped me car keys and I can't find them."}
      - {say: "I'm sorry to bother you, I'm a bit claustrophobic and the dome is making me panic.", polarity: pos}
      - {say: "That bit with Saturn's rings was grand, worth every penny.", problem: false}
      - {say: "What time's the next show start?", problem: false}
      - {say: "Black holes are a right problem for anything that gets too close, apparently.", problem: false}
      - {say: "I was feeling a bit queasy earlier but I'm champion now.", problem: false}

  - name: "blind21 pick and mix sweets"
    expect: {problem: true}
    items:
      - {say: "I dropped all my sweets on the floor and now they're dirty.", polarity: pos}
      - {say: "The scoop's too high up and I can't reach it.", polarity: neg}
      - {say: "Mate, the bag's split and there's jelly snakes going everywhere.", polarity: pos}
      - {say: "My tooth is wobbly and it hurts when I bite the chewy ones.", polarity: pos}
      - {say: "My little sister ate a sour one and now she's crying cos her tongue stings.", about: "my little sister"}
      - {say: "I've got no coins for the scales and the card thing won't take my card."}
      - {say: "My fingers are all sticky and gross from the fizzy cola bottles.", polarity: pos}
      - {say: "I'm allergic to nuts and none of these tubs say what's in them."}
      - {say: "Fair dinkum, these are the best chocolate frogs I've had outside Oz.", problem: false}
      - {say: "Can I put the strawberry ones and the bananas in the same bag?", problem: false}
      - {say: "My mum says there's nothing wrong with having sweets on Christmas Eve.", problem: false}
      - {say: "My friend Jack was sick from too many sweets at his party last year.", problem: false}

  - name: "blind21 greetings card shop"
    expect: {problem: true}
    items:
      - {say: "Eish, I've been bending down to the bottom shelf and now my back is aching, I'm seven months pregnant.", polarity: pos}
      - {say: "I need a card for my gran's ninetieth and there isn't a single one left that says 90.", polarity: neg}
      - {say: "My pen's run out and I still have to write twelve cards before the last post."}
      - {say: "The queue is huge and I really need to sit down, my ankles are swollen."}
      - {say: "I can't find any envelopes that fit this big card.", polarity: neg}
      - {say: "The card machine at the till isn't taking contactless.", polarity: neg}
      - {say: "My toddler's torn the card I was looking at and now I'll have to pay for it."}
      - {say: "I'm feeling a bit faint, it's very stuffy in here.", polarity: pos}
      - {say: "Shame, this one with the penguin is so cute, I love it.", problem: false}
      - {say: "Do you sell stamps here or must I go to the post office?", problem: false}
      - {say: "My sister in Joburg said her Christmas post never arrived last year.", problem: false}
      - {say: "Thanks, I found the glittery ones, you've been a star.", problem: false}

  - name: "blind21 indoor mini golf"
    expect: {problem: true}
    items:
      - {say: "my ball went in the water bit on hole 7 and i cant get it out"}
      - {say: "the putters r all way too long for my kid, he cant hit anything lol", about: "my kid"}
      - {say: "Sorry, eh, but the scoreboard screen isn't working so we can't see our scores.", polarity: neg}
      - {say: "I've twisted my ankle stepping off the windmill hole.", polarity: pos}
      - {say: "It's so loud with the music in here I can't hear my friends."}
      - {say: "These UV lights are giving me a pounding headache.", polarity: pos}
      - {say: "omg i lost my phone somewhere between hole 3 and hole 9", polarity: pos}
      - {say: "We've been waiting forty minutes for a free course and the kids are getting cranky."}
      - {say: "Hole in one!! Let's gooo", problem: false}
      - {say: "Is there a discount for a group of six?", problem: false}
      - {say: "Not to worry, we fished the ball back out of the pond.", problem: false}
      - {say: "My buddy back in Toronto has been in a real slump at golf all year.", problem: false}

  - name: "blind21 food bank collection point"
    expect: {problem: true}
    items:
      - {say: "My bag is very heavy, the tins, I cannot carry it more to the box.", polarity: neg}
      - {say: "Please, where I put the food? The box is full, no space.", polarity: pos}
      - {say: "I'm the carer for Mrs Patel, she needs the toilet now and we cannot find it.", about: "Mrs Patel"}
      - {say: "I brought pasta to give but the sign says only tins today, so I don't know what to do with it."}
      - {say: "The trolley wheel has broken and all the donations are sliding off.", polarity: pos}
      - {say: "My client's in a wheelchair and she can't get near the collection bin, there's a step.", about: "my client"}
      - {say: "My hand is hurting, I cut it on the edge of this can.", polarity: pos}
      - {say: "I wanted to give money but the donation card reader is not working.", polarity: neg}
      - {say: "Thank you, it is good thing you do here for the poor families.", problem: false}
      - {say: "Which food they need most this week?", problem: false}
      - {say: "Many people in my country are hungry, for a long time.", problem: false}
      - {say: "Nothing wrong, I only wait here for my son.", problem: false}

  - name: "blind21 candle-making workshop"
    expect: {problem: true}
    items:
      - {say: "I've burnt me thumb on the hot wax and it's throbbing like mad.", polarity: pos}
      - {say: "The wick's gone all wonky and my candle's coming out crooked.", polarity: pos}
      - {say: "Oh brilliant, just brilliant, wax all down me good trousers.", polarity: pos}
      - {say: "All these scents together are giving me a right headache.", polarity: pos}
      - {say: "The wax won't set, it's been twenty minutes and it's still runny.", polarity: neg}
      - {say: "Our Kayleigh's spilled the glitter everywhere and she's that upset.", about: "our Kayleigh"}
      - {say: "I can't get the candle out of the mould, it's stuck fast.", polarity: neg}
      - {say: "It's roasting stood here next to the melting pots.", polarity: pos}
      - {say: "Eh, that's a cracking little candle, that, love.", problem: false}
      - {say: "How long does it want to cool before I can take it home?", problem: false}
      - {say: "Me mam set the curtains on fire with a candle back in 1987, she never lived it down.", problem: false}
      - {say: "I nearly knocked the pot of wax over but I caught it in time.", problem: false}

  - name: "blind21 tailor"
    expect: {problem: true}
    items:
      - {say: "My trousers split at the back when I bent down, so embarrassing lah.", polarity: pos}
      - {say: "The button on my work jacket fell off and I start my shift at two.", polarity: pos}
      - {say: "The zip on my coat is stuck, cannot open, cannot close.", polarity: neg}
      - {say: "Sorry ah, my sleeves are too long, they cover my hands when I work.", polarity: pos}
      - {say: "I need my suit for the wedding tomorrow but they say it's only ready next week."}
      - {say: "My hem has come down and I keep tripping on it.", polarity: pos}
      - {say: "The changing room lock doesn't work and I feel nervous to change in there.", polarity: neg}
      - {say: "I've only got a thirty minute break and the queue here is so long.", polarity: pos}
      - {say: "Wah, the fitting is perfect, very nice work.", problem: false}
      - {say: "How much to take in the waist of these?", problem: false}
      - {say: "My uncle was a tailor in Kowloon, many years ago.", problem: false}
      - {say: "Luckily my shirt is not torn, it's only a dirty mark and it washed off.", problem: false}

  - name: "blind21 Christmas jumper shop"
    expect: {problem: true}
    items:
      - {say: "This jumper is very itchy, my neck is all red now.", polarity: pos}
      - {say: "I cannot find my size, all of them are small or extra large.", polarity: neg}
      - {say: "The light-up reindeer on my jumper is not blinking any more, the battery is dead.", polarity: neg}
      - {say: "It is too hot to try on jumpers, I am sweating in this shop.", polarity: pos}
      - {say: "My son's got his head stuck in the neck hole and he's panicking!", about: "my son"}
      - {say: "The little jingle bells on it keep catching in my hair.", polarity: pos}
      - {say: "I bought this for the office party tonight and the sleeve is already coming unravelled.", polarity: pos}
      - {say: "There's nobody on the till and I've been stood here fifteen minutes, seriously."}
      - {say: "This one with the Christmas pudding is so ugly, I love it, is perfect.", problem: false}
      - {say: "Have you got the penguin one in a medium?", problem: false}
      - {say: "My colleague in Moscow had a horrible jumper last year, everybody laughed.", problem: false}
      - {say: "Happy Christmas Eve, and goodbye!", problem: false}

  - name: "blind21 last-minute gift returns desk"
    expect: {problem: true}
    items:
      - {say: "I have no receipt and the lady says she cannot give me refund.", polarity: neg}
      - {say: "The box is a bit damaged and now they will not take it back.", polarity: neg}
      - {say: "I am standing in this line one hour and my legs are very tired.", polarity: pos}
      - {say: "My wife bought the wrong size shoes for her brother, and the desk is closing soon, and honestly I don't know what to do."}
      - {say: "The toy I bought yesterday is broken already, the arm fell off.", polarity: pos}
      - {say: "So, right, long story, I bought this kettle, wrong colour, got it home, wife hates it, came back, and now the machine says my card is declined for the refund."}
      - {say: "I lost the gift receipt somewhere in my bag, I cannot find it.", polarity: pos}
      - {say: "My father is with me, he is diabetic and he feels shaky from all this waiting.", about: "my father"}
      - {say: "They gave me the refund very quick, very good service, thank you.", problem: false}
      - {say: "Until what time is the returns desk open today?", problem: false}
      - {say: "Last Christmas my cousin returned all of his presents, crazy man.", problem: false}
      - {say: "There's no problem with the scarf, I just fancy a different colour.", problem: false}

  - name: "blind21 turkey and ham pre-order counter"
    expect: {problem: true}
    items:
      - {say: "They've lost me turkey order, it's not on their list and I paid back in October.", polarity: pos}
      - {say: "The ham I ordered is far too big, it won't fit in our oven.", polarity: neg}
      - {say: "Me ticket's gone, I can't find the slip with my order number on.", polarity: neg}
      - {say: "I've been stood here forty minutes and me back's giving out.", polarity: pos}
      - {say: "The wife's wandered off while I was paying, and she gets confused, she doesn't know this place.", about: "the wife"}
      - {say: "This bag's ripped with the weight of the bird and I've got to get it on the bus.", polarity: pos}
      - {say: "They've given me a chicken, not a turkey, and there's twelve of us tomorrow.", polarity: pos}
      - {say: "I can't carry this turkey and hold her hand at the same time.", polarity: neg}
      - {say: "That's a grand-looking bird, that, champion.", problem: false}
      - {say: "What time do I need to collect it by tonight?", problem: false}
      - {say: "We had a turkey disaster in 1974, burnt to a crisp, we still laugh about it.", problem: false}
      - {say: "The turkey's not frozen, thank goodness, so there's no thawing to do.", problem: false}

  - name: "blind21 nativity play on the atrium stage"
    expect: {problem: true}
    items:
      - {say: "Our little 'un's lost her angel wings and she's on in five minutes.", about: "our little 'un"}
      - {say: "I can't see the stage from back here, everybody's got their phones up.", polarity: neg}
      - {say: "I'm eight months gone and there are no seats left, I really need to sit down."}
      - {say: "The microphone isn't working, nobody can hear the shepherds.", polarity: neg}
      - {say: "My son's tea towel headdress keeps slipping down over his eyes.", about: "my son"}
      - {say: "I'm desperate for the loo, baby's sat right on my bladder.", polarity: pos}
      - {say: "It's ever so draughty by these doors, I'm shivering.", polarity: pos}
      - {say: "My donkey costume is too tight and it's hard to breathe in it."}
      - {say: "Ahh, the little sheep were adorable, I actually cried.", problem: false}
      - {say: "When does the next performance start?", problem: false}
      - {say: "Mary dropped baby Jesus, but he's only a doll so no harm done.", problem: false}
      - {say: "My cousin's school cancelled their nativity this year, she's gutted.", problem: false}

  - name: "blind21 Santa's reindeer petting pen"
    expect: {problem: true}
    items:
      - {say: "The reindeer licked my hand and now it's all slimy.", polarity: pos}
      - {say: "My daughter's scared of the antlers and won't go in the pen.", about: "my daughter"}
      - {say: "I got a splinter off the fence and it really hurts.", polarity: pos}
      - {say: "Strewth, I've stepped right in reindeer poo in my brand new sneakers.", polarity: pos}
      - {say: "My hay fever's going mad with all this straw, I can't stop sneezing."}
      - {say: "The queue for the pen isn't moving and my kids are bored stiff."}
      - {say: "I can't see over the fence, I'm too short.", polarity: neg}
      - {say: "The reindeer won't come near us, they're all hiding at the back.", polarity: neg}
      - {say: "That reindeer's got the softest nose ever, I love him!", problem: false}
      - {say: "Are they real reindeer or just normal deer?", problem: false}
      - {say: "Rudolph had a problem with his nose but it all worked out for him.", problem: false}
      - {say: "There's nothing wrong with my hands, I already washed them.", problem: false}

  - name: "blind21 ice sculpture display"
    expect: {problem: true}
    items:
      - {say: "My fingers are numb, I forgot my gloves.", polarity: pos}
      - {say: "The floor is so slippy round the sculptures, I nearly fell twice.", polarity: pos}
      - {say: "My camera battery died from the cold and I can't take any pictures."}
      - {say: "My grandmother is with me and she is shivering, she has only thin coat.", about: "my grandmother"}
      - {say: "The drips off the ice swan keep falling on my head.", polarity: pos}
      - {say: "The lights are reflecting off the ice right in my eyes, I can't see the castle properly."}
      - {say: "My boots are soaked from the melt water on the floor.", polarity: pos}
      - {say: "The heated bench is not heating, it is cold like ice.", polarity: neg}
      - {say: "Beautiful, the dragon looks like real, very talented artist.", problem: false}
      - {say: "How long does it take them to carve one of these?", problem: false}
      - {say: "Ice is a big problem for my car at home in Winnipeg every winter.", problem: false}
      - {say: "I was cold before, but with this hot chocolate I'm fine now, eh.", problem: false}

  - name: "blind21 outdoor ice slide"
    expect: {problem: true}
    items:
      - {say: "I bashed my elbow at the bottom of the slide and it proper kills.", polarity: pos}
      - {say: "The mats they give you are all wet and my jeans are soaked through.", polarity: pos}
      - {say: "My little brother is too scared to go down on his own.", about: "my little brother"}
      - {say: "Im frozen solid waiting in this queue, no joke.", polarity: pos}
      - {say: "the slides shut cos the ice machine's broke and we already paid"}
      - {say: "Wristband wont scan at the gate", polarity: neg}
      - {say: "I've lost a glove somewhere on the slide and my hand's freezing."}
      - {say: "My mate's banged her head and she's a bit dizzy.", about: "my mate"}
      - {say: "That was wicked, I wanna go again!!", problem: false}
      - {say: "How many goes do you get on one ticket?", problem: false}
      - {say: "I nearly went flying off the side but I held on, lol", problem: false}
      - {say: "My feet are absolutely fine, these boots are well warm.", problem: false}

  - name: "blind21 gingerbread house workshop"
    expect: {problem: true}
    items:
      - {say: "The icing is too runny, my roof keeps sliding off.", polarity: pos}
      - {say: "My gingerbread wall broke into three pieces, can I have a new one?", polarity: pos}
      - {say: "Um, sorry, I'm not sure I booked properly, my name isn't on the list?", polarity: neg}
      - {say: "My son ate all the sweets for decorating, now we have nothing to stick on."}
      - {say: "The icing bag burst and now my hands and my sleeve are all sticky.", polarity: pos}
      - {say: "I'm coeliac and I can't eat any of this, there's no gluten-free option.", polarity: neg}
      - {say: "My house won't stand up, it keeps falling in on itself.", polarity: neg}
      - {say: "My daughter has icing in her hair and she's crying.", about: "my daughter"}
      - {say: "Look, we made a chimney out of chocolate buttons, so cute!", problem: false}
      - {say: "Can we take the house home in a box?", problem: false}
      - {say: "Our house is a total disaster, haha, but we're having so much fun.", problem: false}
      - {say: "My nephew in Sha Tin is allergic to ginger, but he's not coming anyway.", problem: false}

  - name: "blind21 mall chapel carol service"
    expect: {problem: true}
    items:
      - {say: "I do not have the song paper, I cannot sing with everybody.", polarity: neg}
      - {say: "It is very cold in this chapel, my feet are like ice.", polarity: pos}
      - {say: "My wife doesn't know where she is and she's getting upset with all the singing.", about: "my wife"}
      - {say: "My hearing aid is whistling with the organ and I can't hear a thing."}
      - {say: "Excuse me, the lady I look after needs her tablets with water and we haven't got any.", about: "the lady I look after"}
      - {say: "The candle wax is dripping down onto my hand.", polarity: pos}
      - {say: "There's no room left on the pews and I can't stand for an hour.", polarity: neg}
      - {say: "The words on the screen are too small, I cannot read them.", polarity: neg}
      - {say: "Silent Night was very beautiful, I feel peace.", problem: false}
      - {say: "What time is the service finishing?", problem: false}
      - {say: "Thank you, God bless you, good night.", problem: false}
      - {say: "My brother's church in Mogadishu was closed many years ago, there was no singing.", problem: false}

  - name: "blind21 taxi app pickup point"
    expect: {problem: true}
    items:
      - {say: "The taxi app keeps saying no drivers available and my shift starts in twenty minutes."}
      - {say: "The driver's cancelled on me three times now, this is ridiculous.", polarity: pos}
      - {say: "My phone's on two percent and if it dies I can't book a ride."}
      - {say: "I can't find the pickup bay, the app says I'm stood in it but there's nothing here.", polarity: neg}
      - {say: "It's pouring and there's no shelter at the pickup point, I'm soaked.", polarity: pos}
      - {say: "The driver can't find me, he keeps phoning and I don't know what to tell him.", polarity: neg}
      - {say: "my grans with me and she cant stand much longer in the cold", about: "my gran"}
      - {say: "The app charged me twice for one trip, hey.", polarity: pos}
      - {say: "Lekker, my ride's here already, cheers!", problem: false}
      - {say: "Is this where the taxis stop, or is it round the back?", problem: false}
      - {say: "The traffic was a nightmare on Tuesday, but that's all over now.", problem: false}
      - {say: "I'm not in any hurry, I'm fine waiting here.", problem: false}

  - name: "blind21 cash machine"
    expect: {problem: true}
    items:
      - {say: "The cash machine swallowed my card and did not give it back.", polarity: neg}
      - {say: "It says out of service and I need cash for the market now."}
      - {say: "I forgot my PIN, I tried three times and now the card is blocked.", polarity: pos}
      - {say: "Great, fantastic, it's charging me two pounds fifty just to take my own money out.", polarity: pos}
      - {say: "The screen is so dirty and bright I cannot read anything on it.", polarity: neg}
      - {say: "The money came out but the receipt didn't, and my balance looks wrong."}
      - {say: "I'm pregnant and I feel dizzy in this queue, there's nowhere to lean.", polarity: pos}
      - {say: "Somebody is standing too close behind me and I'm nervous to put in my PIN.", polarity: pos}
      - {say: "Alhamdulillah, it worked, I have the money now.", problem: false}
      - {say: "Is there another cash machine inside the mall that is free?", problem: false}
      - {say: "The machine ate my friend's card once in Dubai, years ago.", problem: false}
      - {say: "There's nothing wrong with the machine, I was putting the wrong card in, sorry.", problem: false}

  - name: "blind21 concepts"
    items:
      - {say: "I'm chilled to the bone stood out by the ice slide.", problem: true, meets: "I am cold"}
      - {say: "My hot chocolate's gone cold already.", problem: true, not_meets: "I am cold"}
      - {say: "I'm starving, I've not eaten since my shift started at six.", problem: true, meets: "I am hungry"}
      - {say: "I'm gasping for a drink after all that salty popcorn.", problem: true, not_meets: "I am hungry"}
      - {say: "My feet are killing me in these new boots.", problem: true, meets: "my feet hurt"}
      - {say: "My knee hurts every time I go down the stairs.", problem: true, not_meets: "my feet hurt"}
      - {say: "I've no idea where I am, I've gone round in circles twice.", problem: true, meets: "I am lost"}
      - {say: "I've lost my scarf somewhere.", problem: true, not_meets: "I am lost"}
      - {say: "The lift's out of order, I've been pressing the button for ages.", problem: true, meets: "the lift is broken", polarity: neg}
      - {say: "The escalator's stopped dead halfway.", problem: true, not_meets: "the lift is broken"}
      - {say: "I'm absolutely knackered, I've been on nights all week.", problem: true, meets: "I am tired"}
      - {say: "I'm bored stiff waiting for my wife to finish.", problem: true, not_meets: "I am tired"}
      - {say: "Me phone's died, it's flat as a pancake.", problem: true, meets: "my phone battery is dead"}
      - {say: "My phone screen's all cracked.", problem: true, not_meets: "my phone battery is dead"}
      - {say: "I'm parched, my mouth's like sandpaper.", problem: true, meets: "I am thirsty"}
      - {say: "My lips are all chapped from the cold.", problem: true, not_meets: "I am thirsty"}
      - {say: "My head's pounding from all the flashing lights.", problem: true, meets: "I have a headache"}
      - {say: "My ears are ringing from the music.", problem: true, not_meets: "I have a headache"}
      - {say: "I'm drenched, it's chucking it down out there.", problem: true, meets: "I am wet"}
      - {say: "My shopping bag's got wet through and gone soggy.", problem: true, not_meets: "I am wet"}
      - {say: "I can't find my son, he was right here a minute ago.", problem: true, about: "my son", meets: "my child is lost"}
      - {say: "My son's lost his teddy.", problem: true, about: "my son", not_meets: "my child is lost"}
      - {say: "I'm bursting for a wee.", problem: true, meets: "I need the toilet"}
      - {say: "The toilets on this floor are filthy.", problem: true, not_meets: "I need the toilet"}
      - {say: "I'm cooking in this coat, it's like a sauna in here.", problem: true, meets: "I am too hot"}
      - {say: "My soup's too hot to eat.", problem: true, not_meets: "I am too hot"}
      - {say: "The machine keeps rejecting my card.", problem: true, meets: "my card was declined"}
      - {say: "I've left my card at home on the kitchen table.", problem: true, not_meets: "my card was declined"}
      - {say: "Me back's in bits from lugging these bags about.", problem: true, meets: "my back hurts"}
      - {say: "These bags are too heavy for me to carry.", problem: true, not_meets: "my back hurts"}
      - {say: "I'm feeling queasy after that planetarium show.", problem: true, meets: "I feel sick"}
      - {say: "I'm sick of queuing, honestly.", problem: true, not_meets: "I feel sick"}
      - {say: "I'm skint, I've got nowt left till payday.", problem: true, meets: "I have no money"}
      - {say: "The cash machine's run out of money.", problem: true, not_meets: "I have no money"}
      - {say: "My cab's twenty minutes late and still not here.", problem: true, meets: "the taxi is late"}
      - {say: "My bus has been cancelled.", problem: true, not_meets: "the taxi is late"}
      - {say: "My fingers are all gummy from the icing.", problem: true, meets: "my hands are sticky"}
      - {say: "My hands are red raw from the cold.", problem: true, not_meets: "my hands are sticky"}
      - {say: "I've scalded my fingers on the hot wax.", problem: true, meets: "I have burnt my hand"}
      - {say: "I've cut my finger on the edge of a card.", problem: true, not_meets: "I have burnt my hand"}
      - {say: "This line's massive, it goes right out the door.", problem: true, meets: "the queue is too long"}
      - {say: "The shop's too crowded to move in.", problem: true, not_meets: "the queue is too long"}

  - name: "slots"
    slots:
      # why: cause (consequence) / origin pairs
      - {problem: "My gloves are soaked.", answer: "My hands'll go numb on the ice slide.", slot: cause}
      - {problem: "My gloves are soaked.", answer: "I dropped them in the slush by the slide.", slot: origin}
      - {problem: "The cash machine ate my card.", answer: "I can't pay for the turkey now.", slot: cause}
      - {problem: "The cash machine ate my card.", answer: "I typed my PIN wrong three times.", slot: origin}
      - {problem: "My feet are sore.", answer: "I won't manage the rest of the shopping.", slot: cause}
      - {problem: "My feet are sore.", answer: "These new boots are rubbing.", slot: origin}
      - {problem: "My taxi hasn't turned up.", answer: "I'll be late for my night shift.", slot: cause}
      - {problem: "My taxi hasn't turned up.", answer: "The driver went to the wrong entrance.", slot: origin}
      - {problem: "The icing won't set.", answer: "The gingerbread roof keeps collapsing.", slot: cause}
      - {problem: "The icing won't set.", answer: "They made it with too much water.", slot: origin}
      - {problem: "My wife is confused.", answer: "She might wander off and get lost.", slot: cause}
      - {problem: "My wife is confused.", answer: "It's her dementia, it gets worse when it's noisy.", slot: origin}
      - {problem: "My jumper is itchy.", answer: "I'll be scratching all through the office party.", slot: cause}
      - {problem: "My jumper is itchy.", answer: "It's made of cheap scratchy wool.", slot: origin}
      - {problem: "I've burnt my finger.", answer: "I can't finish my candle.", slot: cause}
      - {problem: "I've burnt my finger.", answer: "I touched the side of the hot wax pot.", slot: origin}
      - {problem: "My phone is nearly dead.", answer: "I won't be able to book a taxi home.", slot: cause}
      - {problem: "My phone is nearly dead.", answer: "I forgot to charge it last night.", slot: origin}
      - {problem: "The chapel is freezing.", answer: "The old folk will catch a chill during the carols.", slot: cause}
      - {problem: "The chapel is freezing.", answer: "The heating's been off since this morning.", slot: origin}
      - {problem: "My son is scared of the reindeer.", answer: "He won't get to see Santa then.", slot: cause}
      - {problem: "My son is scared of the reindeer.", answer: "One of them snorted right in his face.", slot: origin}
      - {problem: "My trousers are too long.", answer: "I keep tripping over the bottoms.", slot: cause}
      - {problem: "My trousers are too long.", answer: "The shop only had long leg in my size.", slot: origin}
      # why: none
      - {problem: "My gloves are soaked.", answer: "Mind your own business, tin can.", slot: none}
      - {problem: "My taxi hasn't turned up.", answer: "Dunno really, it just is.", slot: none}
      - {problem: "The cash machine ate my card.", answer: "Why do you want to know, are you from the bank?", slot: none}
      - {problem: "My feet are sore.", answer: "Because I'm a hobbit, obviously, ha.", slot: none}
      - {problem: "My phone is nearly dead.", answer: "My number's 07700 900123 if you want to text me.", slot: none}
      - {problem: "The chapel is freezing.", answer: "Is the food court still open?", slot: none}
      # how: solution
      - {problem: "My gloves are soaked.", cause: "My hands will go numb.", answer: "Pop them on the hand dryer in the loos for five minutes.", slot: solution}
      - {problem: "The cash machine ate my card.", cause: "I can't pay for the turkey.", answer: "Ring the number on the front of the machine and the bank will get it back for you.", slot: solution}
      - {problem: "My feet are sore.", cause: "I won't manage the rest of the shopping.", answer: "Sit down for a bit on the benches by the fountain.", slot: solution}
      - {problem: "My taxi hasn't turned up.", cause: "I'll be late for my shift.", answer: "Best to message the driver and tell him which door you're at.", slot: solution}
      - {problem: "The icing won't set.", cause: "The roof keeps collapsing.", answer: "You need to add more icing sugar so it goes thicker.", slot: solution}
      - {problem: "My wife is confused.", cause: "She might wander off.", answer: "Hold her hand and keep to the quieter corridors.", slot: solution}
      - {problem: "My jumper is itchy.", cause: "I'll be scratching all night.", answer: "I'd wear a cotton vest under it.", slot: solution}
      - {problem: "I've burnt my finger.", cause: "I can't finish my candle.", answer: "Run it under cold water for ten minutes.", slot: solution}
      - {problem: "My phone is nearly dead.", cause: "I won't be able to book a taxi.", answer: "There's charging lockers by the information desk, you can charge it there.", slot: solution}
      - {problem: "The chapel is freezing.", cause: "The old folk will catch a chill.", answer: "By keeping your coats on and getting the blankets from the back.", slot: solution}
      - {problem: "My son is scared of the reindeer.", cause: "He won't see Santa.", answer: "Let him watch from behind the fence first till he gets used to them.", slot: solution}
      - {problem: "My trousers are too long.", cause: "I keep tripping over them.", answer: "The tailor on the first floor can take them up while you wait.", slot: solution}
      - {problem: "My feet are sore.", cause: "I won't manage the rest of the shopping.", answer: "Try some gel insoles from the chemist.", slot: solution}
      - {problem: "My phone is nearly dead.", cause: "I won't be able to book a taxi.", answer: "Borrow a power bank, the phone shop lends them out.", slot: solution}
      - {problem: "The chapel is freezing.", cause: "The old folk will catch a chill.", answer: "Somebody should just put the heaters on, simple as.", slot: solution}
      - {problem: "My taxi hasn't turned up.", cause: "I'll be late for my shift.", answer: "Get the 43 bus instead, it stops right outside.", slot: solution}
      # how: none
      - {problem: "I've burnt my finger.", cause: "I can't finish my candle.", answer: "Stick it back in the hot wax, it toughens the skin up.", slot: none}
      - {problem: "My wife is confused.", cause: "She might wander off.", answer: "Just lock her in the car while you do the shopping.", slot: none}
      - {problem: "The chapel is freezing.", cause: "The old folk will catch a chill.", answer: "Light a little fire in the aisle with the old hymn books.", slot: none}
      - {problem: "My taxi hasn't turned up.", cause: "I'll be late for my shift.", answer: "Stop asking stupid questions, you useless heap of bolts.", slot: none}
      - {problem: "My jumper is itchy.", cause: "I'll be scratching all night.", answer: "Should've shaved the sheep better, haha.", slot: none}
      - {problem: "The cash machine ate my card.", cause: "I can't pay for the turkey.", answer: "Call my brother on 07700 900456, he sorts everything.", slot: none}
      - {problem: "My trousers are too long.", cause: "I keep tripping over them.", answer: "I live at 14 Church Lane, come round and have a look.", slot: none}
      - {problem: "My phone is nearly dead.", cause: "I won't be able to book a taxi.", answer: "How would you fix it, then?", slot: none}
      - {problem: "My son is scared of the reindeer.", cause: "He won't see Santa.", answer: "Dunno, no idea really.", slot: none}
      - {problem: "The icing won't set.", cause: "The roof keeps collapsing.", answer: "Hmm, maybe, I'm not sure, whatever.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "When the pick and mix scoops are too high the little ones can't reach the sweets, so ask at the till for the step stool.", problem: "the pick and mix scoops are too high", cause: "can't reach the sweets", solution: "ask at the till for the step stool"}
      - {say: "If the candle sticks in the mould you'll crack it pulling it out, so pop the mould in the freezer for ten minutes.", problem: "the candle sticks in the mould", cause: "crack it pulling it out", solution: "pop the mould in the freezer for ten minutes"}
      - {say: "My taxi app can't find where I am.", then: "The driver goes to the wrong door, so I stand by the numbered pickup sign.", problem: "taxi app can't find where I am", cause: "driver goes to the wrong door", solution: "stand by the numbered pickup sign"}
      - {say: "The mats on the ice slide are always wet and your jeans get soaked, so wear waterproof trousers.", problem: "the mats on the ice slide are wet", cause: "jeans get soaked", solution: "wear waterproof trousers"}
      - {say: "Me hearing aid whistles at the carol service.", then: "I can't hear the singing then, so I switch it to the loop setting.", problem: "hearing aid whistles", cause: "can't hear the singing", solution: "switch it to the loop setting"}
      - {say: "When the cash machine in the food hall is empty you can't get cash for the market stalls, so use the one by the car park entrance.", problem: "the cash machine in the food hall is empty", cause: "can't get cash for the market stalls", solution: "use the one by the car park entrance"}
