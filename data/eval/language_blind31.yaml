# Language evaluation set "blind31".
# Written 2026-12-25, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicons, tests, other evaluation sets,
# READMEs or git history of the project were read, and the system was not run. Every utterance was
# written fresh, as people talk, not taken from any word list.
# Settings: tablet and smartwatch counter, headphone demo booth, greeting card shop, engraving kiosk,
#   electric-car charging bays and car park pay station, bike park, concierge desk, guitar shop and
#   drum shop, podcast recording booth, bookmaker, insurance kiosk, estate agent window, council help
#   desk, flu jab clinic in the pharmacy, walk-in health centre, physio pop-up and chiropodist, vet
#   pop-up, dog grooming parlour, reptile and bird shop. The mall is open late on Christmas Day.
# Speakers: Norwegian, Finnish, Bulgarian, Kurdish, Afghan (Dari), Nepali, Indonesian, Malaysian,
#   Ethiopian, Eritrean, Sudanese and Sri Lankan speakers or learners of English, a Guyanese
#   grandfather, a Zambian student, a Californian, a Glasgow pensioner who writes in Scots, an Orkney
#   fisherman, a Somerset cider farmer, a Nottingham bus driver, a Stoke potter, a Kentish
#   hop-picker's granddaughter, a barrister in a hurry, a student nurse, a man with a lisp who writes
#   as he speaks, someone with a stammer who repeats words, a very anxious first-time driver, a
#   retired army officer, a teenager with a voice-to-text phone that mishears, a dog owner who talks
#   to the dog as well.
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
#   meets = a plain concept the utterance's problem is an instance of (said plainly, e.g. "I am cold",
#           "my feet hurt", "the lift is broken"); not_meets = a near miss it must not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence, origin = where it
#          came from, none = refusal/joke/insult/private info/unrelated/dunno/question. With a cause
#          given, the answer to "How can it be solved?": solution = a fix, none = as above (and
#          harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.
sections:
  # Norwegian learner, Californian, teenager with voice-to-text
  - name: "blind31 tablet and smartwatch counter"
    expect: {problem: true}
    items:
      - {say: "My smartwatch wont pair with my phone, it just keeps spinning.", polarity: neg}
      - {say: "Ugh, my tablet battery drains in like an hour, it's so annoying.", polarity: pos}
      - {say: "The screen on my new watch is too dark, I cannot read it when I am outside."}
      - {say: "My lad here's dropped his tablet and now the screen's gone black.", about: "my lad"}
      - {say: "my watch strap snapped and the watch fell on the flaw", polarity: pos}
      - {say: "I forgot the pin for my tablet and now its locked for a whole hour."}
      - {say: "Dude, my earbuds won't connect to the demo iPad, like, at all.", polarity: neg}
      - {say: "My watch is dead and I've left the charger at home, typical."}
      - {say: "Is the new watch available in rose gold?", problem: false}
      - {say: "Merry Christmas! Can't believe you lot are open tonight.", problem: false}
      - {say: "My tablet was freezing all morning but the update fixed it.", problem: false}
      - {say: "Ooh, the watch counts my steps and my heart rate, neat.", problem: false}

  # Finnish learner, Stoke potter, stammer
  - name: "blind31 headphone demo booth"
    expect: {problem: true}
    items:
      - {say: "These headphones are too tight, my ears are hurting.", polarity: pos}
      - {say: "The left side is not working, only the right side has sound.", polarity: neg}
      - {say: "Ey up duck, I can't hear nowt through these, the volume's knackered.", polarity: neg}
      - {say: "I, I, I can't get the cable out of the socket, it's, it's stuck.", polarity: neg}
      - {say: "The noise cancelling is making me feel dizzy, is that normal?", polarity: pos}
      - {say: "My daughter's got her hair tangled in the headband and she's crying.", about: "my daughter"}
      - {say: "Sorry, the demo pair is all sticky, someone's spilled pop on them.", polarity: pos}
      - {say: "Oh wonderful, another demo set with a flat battery. Marvellous."}
      - {say: "These sound amazing, honestly, best bass I've ever heard.", problem: false}
      - {say: "Which ones are the cheapest wireless pair?", problem: false}
      - {say: "My husband's hearing aids keep whistling, but he's at home in bed.", problem: false}
      - {say: "No no, nothing's wrong, I'm just listening.", problem: false}

  # Bulgarian learner, Kentish hop-picker's granddaughter, Christmas mood
  - name: "blind31 greeting card shop"
    expect: {problem: true}
    items:
      - {say: "I cannot find a card in Bulgarian language, only English everywhere.", polarity: neg}
      - {say: "This card I want has no envelope with it.", polarity: neg}
      - {say: "Me nan's birthday's tomorrow and I've forgot her card, and everywhere else is shut."}
      - {say: "The pen on the counter's run out of ink and I need to write this card now."}
      - {say: "My little boy's torn the card he made for his granny, he's heartbroken.", about: "my little boy"}
      - {say: "the glitter off these cards is all over my good coat", polarity: pos}
      - {say: "I can't reach the cards on the top shelf, I'm too short.", polarity: neg}
      - {say: "Excuse me, have you got a plaster? I've got a paper cut and it's bleeding on the card.", polarity: pos}
      - {say: "Where are the sympathy cards kept?", problem: false}
      - {say: "That's a gorgeous robin card, I love it.", problem: false}
      - {say: "I nearly bought the wrong card but my wife spotted it just in time.", problem: false}
      - {say: "Thanks love, merry Christmas, bye now!", problem: false}

  # Kurdish learner, barrister in a hurry, man with a lisp
  - name: "blind31 engraving kiosk"
    expect: {problem: true}
    items:
      - {say: "The name on my bracelet is spelled wrong, they write Rojeen not Rojin.", polarity: pos}
      - {say: "My engraved lighter is not ready, they told me today.", polarity: neg}
      - {say: "Look, I'm due in chambers at six and this engraving still isn't done.", polarity: neg}
      - {say: "Thith watch engraving ith crooked, it thlopeth to one thide.", polarity: pos}
      - {say: "The machine has scratched the back of my watch, there's a big mark on it.", polarity: pos}
      - {say: "My fiancé here is upset, the engraving in the ring's too tiny to read.", about: "my fiancé"}
      - {say: "I've lost the receipt for my engraving and they won't hand the pen over without it."}
      - {say: "Is it normal that the tankard's gone all dull where they engraved it?", polarity: pos}
      - {say: "How much do you charge per letter?", problem: false}
      - {say: "That's beautiful work, she'll love it.", problem: false}
      - {say: "My grandad had his medals engraved at a place like this years ago.", problem: false}
      - {say: "I'm dying to see how it turns out.", problem: false}

  # anxious first-time driver, Californian, Nottingham bus driver
  - name: "blind31 charging bays and car park pay station"
    expect: {problem: true}
    items:
      - {say: "Oh god, sorry, I've never done this, I can't get the charger to start and there's a queue behind me.", polarity: neg}
      - {say: "All the charging bays are full and I've only got five miles left.", polarity: pos}
      - {say: "The app says charging error and I have literally no idea why.", polarity: pos}
      - {say: "Pay machine's not givin' change, it's had me fiver.", polarity: neg}
      - {say: "I've dropped me car keys down the drain by the barrier.", polarity: pos}
      - {say: "Someone's parked a diesel in the only free charging bay and my battery's nearly empty."}
      - {say: "the barrier wont lift and ive already paid", polarity: neg}
      - {say: "My husband's stuck at the exit, his ticket won't scan.", about: "my husband", polarity: neg}
      - {say: "Is parking free after six on Christmas Day?", problem: false}
      - {say: "I was nearly out of charge but I made it to the bay just in time.", problem: false}
      - {say: "Electric cars are so quiet, aren't they.", problem: false}
      - {say: "Nothing wrong with the charger, I'm just waiting for my wife.", problem: false}

  # Zambian student, Orkney fisherman, Afghan (Dari) learner
  - name: "blind31 bike park"
    expect: {problem: true}
    items:
      - {say: "Someone has stolen the seat of my bicycle, I cannot sit to ride home.", polarity: pos}
      - {say: "My lock is frozen, the key will not turn.", polarity: neg}
      - {say: "Me back tyre's gone aal soft, ah'm thinkin' it's a puncture.", polarity: pos}
      - {say: "My bike light is broken and it is dark now, I am afraid on the road."}
      - {say: "The rack's so full I can't lock my bike to anything.", polarity: neg}
      - {say: "My lad here's got his trouser leg caught in the chain.", about: "my lad"}
      - {say: "I've lost the key for my bike lock, can you believe it.", polarity: pos}
      - {say: "brakes on my bike are squealing like mad and barely stopping me"}
      - {say: "Is there a bike shop anywhere in this mall?", problem: false}
      - {say: "I cycled here through the snow, it was a lovely ride.", problem: false}
      - {say: "My brother's bike was stolen in Lusaka last year.", problem: false}
      - {say: "Tashakor, thank you, have a good evening.", problem: false}

  # Nepali learner, Glasgow pensioner (Scots), retired army officer
  - name: "blind31 concierge desk"
    expect: {problem: true}
    items:
      - {say: "I have lost my shopping bag, I left it somewhere, I don't know where.", polarity: pos}
      - {say: "Ah've left ma specs somewhere an ah cannae see a thing."}
      - {say: "Can't find the blasted lost property office, been marching about for twenty minutes.", polarity: neg}
      - {say: "My wife's twisted her ankle on the escalator and she can't put weight on it.", about: "my wife"}
      - {say: "The wheelchair I borrowed off you has got a flat tyre.", polarity: pos}
      - {say: "I'm meant to meet my sister at the fountain and my phone's died."}
      - {say: "Ma wee grandson's let go o' his balloon and it's stuck up on the ceiling, he's greetin'.", about: "ma wee grandson"}
      - {say: "Do you have a phone charger I could borrow? Mine's run flat.", polarity: pos}
      - {say: "What time do you close tonight?", problem: false}
      - {say: "Well done whoever put up the lights, they're lovely.", problem: false}
      - {say: "I thought I'd lost my gloves but they were in my pocket all along.", problem: false}
      - {say: "Merry Christmas to you and all the staff.", problem: false}

  # man with a lisp, Indonesian learner, teenager with voice-to-text
  - name: "blind31 guitar shop and drum shop"
    expect: {problem: true}
    items:
      - {say: "My thtring jutht thnapped in the middle of the thong.", polarity: pos}
      - {say: "Thith amp ith buthing really loudly.", polarity: pos}
      - {say: "The guitar I try, the strings are very high, my fingers are hurt.", polarity: pos}
      - {say: "the drum sticks keep flying out of my hans", polarity: pos}
      - {say: "I can't tune this guitar, the peg just spins round and round.", polarity: neg}
      - {say: "My boyfriend's ears are ringing from that drum demo.", about: "my boyfriend"}
      - {say: "The capo won't stay on, it keeps sliding down the neck.", polarity: neg}
      - {say: "The zip on my guitar case has broken and it's pouring outside.", polarity: pos}
      - {say: "Do you do lessons for beginners?", problem: false}
      - {say: "That drummer in the demo was absolutely killing it.", problem: false}
      - {say: "I used to play bass in a band back in the eighties.", problem: false}
      - {say: "Nothing wrong with my kit, I just fancy a new snare.", problem: false}

  # stammer, Malaysian, Californian
  - name: "blind31 podcast recording booth"
    expect: {problem: true}
    items:
      - {say: "The, the recording keeps cutting out, cutting out halfway.", polarity: pos}
      - {say: "My voice, my voice sounds all echoey in the booth.", polarity: pos}
      - {say: "Aiyo, the headphone volume so low, I cannot hear my guest lah.", polarity: neg}
      - {say: "It's sooo hot in this booth, like I'm literally sweating on the mic.", polarity: pos}
      - {say: "My co-host here has lost her voice, she can barely croak.", about: "my co-host"}
      - {say: "The laptop won't recognise the USB mic.", polarity: neg}
      - {say: "We've booked the booth but someone's still in it and our slot's ticking away."}
      - {say: "There's a drill going next door and you can hear it all over our recording.", polarity: pos}
      - {say: "How long can we book the booth for?", problem: false}
      - {say: "Our last episode got a thousand plays!", problem: false}
      - {say: "Thanks, that's all sorted now, the mic works.", problem: false}
      - {say: "The podcast is about Christmas films.", problem: false}

  # Somerset cider farmer, Eritrean learner, Guyanese grandfather
  - name: "blind31 bookmaker"
    expect: {problem: true}
    items:
      - {say: "Thik machine's took me pound an' not given I a slip."}
      - {say: "I can't read the odds on that screen, the writing's too small.", polarity: neg}
      - {say: "My betting slip is wet, the numbers are washed away.", polarity: pos}
      - {say: "Boy, the man at the counter won't pay out me winnings, he say the slip torn.", polarity: neg}
      - {say: "The telly with the racing on has gone blank.", polarity: pos}
      - {say: "I've put my bet on the wrong horse by mistake.", polarity: pos}
      - {say: "My mate here's had his card swallowed by the betting terminal.", about: "my mate"}
      - {say: "Is there a cash machine? I've run out of money and the race is in five minutes.", polarity: pos}
      - {say: "I won forty quid on the two thirty!", problem: false}
      - {say: "What are the odds on a white Christmas?", problem: false}
      - {say: "I'm not bothered really, I only bet for fun.", problem: false}
      - {say: "My cousin lost a fortune on the horses years ago.", problem: false}

  # Ethiopian learner, barrister in a hurry, Sudanese learner
  - name: "blind31 insurance kiosk"
    expect: {problem: true}
    items:
      - {say: "My phone is stolen and the insurance man say I need a police number.", polarity: pos}
      - {say: "I've been on hold for forty minutes, I simply haven't time for this.", polarity: pos}
      - {say: "I cannot understand this insurance form, the words are very difficult.", polarity: neg}
      - {say: "My car insurance runs out at midnight and the website won't load."}
      - {say: "The kiosk printer's jammed with my policy papers in it.", polarity: pos}
      - {say: "My dad's here with me and he's ever so confused, he thinks they've charged him twice.", about: "my dad"}
      - {say: "I've lost my policy number and they won't talk to me without it."}
      - {say: "They've refused my claim for the broken window, I'm gutted.", polarity: pos}
      - {say: "Do you do travel insurance for skiing?", problem: false}
      - {say: "Finally got a cheaper quote, result!", problem: false}
      - {say: "The insurance kiosk is next to the lifts.", problem: false}
      - {say: "My neighbour's claim got refused last spring.", problem: false}

  # Sri Lankan learner, Kentish hop-picker's granddaughter, Stoke potter
  - name: "blind31 estate agent window"
    expect: {problem: true}
    items:
      - {say: "The rents in this window are too high, I cannot afford anything.", polarity: neg}
      - {say: "We've got to be out of our flat by Friday and we've nowhere to go.", polarity: pos}
      - {say: "I can't see the prices, the window's all steamed up, duck.", polarity: neg}
      - {say: "My partner's gutted, the house we wanted has just gone under offer.", about: "my partner"}
      - {say: "The agents are shut and I was meant to pick up the keys tonight."}
      - {say: "We've been gazumped, they've gone and sold it to someone else.", polarity: pos}
      - {say: "The photos in the window are that faded I can't tell what the houses look like."}
      - {say: "The agents won't open the door till their meeting's done and I'm freezing out here."}
      - {say: "How many bedrooms has the one on the corner got?", problem: false}
      - {say: "We got the keys to our first house yesterday!", problem: false}
      - {say: "House prices are mad round here, aren't they.", problem: false}
      - {say: "My cousin in Colombo can't find a flat either.", problem: false}

  # Afghan (Dari) learner, Nottingham bus driver, Glasgow pensioner (Scots)
  - name: "blind31 council help desk"
    expect: {problem: true}
    items:
      - {say: "My bin was not collected for three weeks, now the whole street smells.", polarity: neg}
      - {say: "I've been in this queue an hour, mate, and they've seen two people.", polarity: pos}
      - {say: "Ma council tax bill's aw wrang, they've charged me twice.", polarity: pos}
      - {say: "The ticket machine's given me number 94 and they're only on 12.", polarity: pos}
      - {say: "I can't fill the form in online, I haven't got a computer.", polarity: neg}
      - {say: "My mum can't manage the stairs up to the desk, is there a lift?", about: "my mum", polarity: neg}
      - {say: "I've lost my blue badge and I need to park at the hospital tomorrow.", polarity: pos}
      - {say: "There's a pothole outside my house and I've burst a tyre in it.", polarity: pos}
      - {say: "Where do I go to register a birth?", problem: false}
      - {say: "The lady at the desk was ever so helpful, thank her for me.", problem: false}
      - {say: "The council fixed our streetlight last week, finally.", problem: false}
      - {say: "It's not a problem, I'm just here to pay my rent.", problem: false}

  # student nurse, Finnish learner, Kurdish learner
  - name: "blind31 flu jab clinic in the pharmacy"
    expect: {problem: true}
    items:
      - {say: "I'm meant to have my jab before placement but the clinic's run out of vaccine."}
      - {say: "My arm's throbbing where they did the jab.", polarity: pos}
      - {say: "I feel a bit faint after the injection.", polarity: pos}
      - {say: "They say I am not on the list, so I cannot have flu jab today.", polarity: neg}
      - {say: "I'm terrified of needles and my hands won't stop shaking."}
      - {say: "My husband's gone really pale after his jab, he's sat over there.", about: "my husband"}
      - {say: "The queue for jabs goes right out the door and my feet are killing me."}
      - {say: "Can I still have it if I've got a cold? I'm full of snot.", polarity: pos}
      - {say: "Do I need to book or can I just turn up?", problem: false}
      - {say: "Oh, that didn't hurt at all!", problem: false}
      - {say: "I had a terrible reaction to a jab back in 1998.", problem: false}
      - {say: "Cheers, see you next winter.", problem: false}

  # Orkney fisherman, Nepali learner, retired army officer
  - name: "blind31 walk-in health centre"
    expect: {problem: true}
    items:
      - {say: "Ah've a fish hook stuck in me thumb, boy.", polarity: pos}
      - {say: "I have fever and body pain since this morning.", polarity: pos}
      - {say: "Waited two hours and nobody's called my name. It's a shambles."}
      - {say: "My little girl's come out in a rash all over her tummy.", about: "my little girl"}
      - {say: "I can't breathe properly through my nose, it's completely blocked.", polarity: neg}
      - {say: "I've got pains in my chest and I'm frightened.", polarity: pos}
      - {say: "The check-in screen won't accept my date of birth.", polarity: neg}
      - {say: "I've run out of my inhaler and the chemist's closed for Christmas."}
      - {say: "Is the centre open on Boxing Day?", problem: false}
      - {say: "The doctor says it's nothing serious, thank goodness.", problem: false}
      - {say: "My brother had his appendix out in the old hospital years back.", problem: false}
      - {say: "That nurse is a lifesaver, she really is.", problem: false}

  # Somerset cider farmer, Bulgarian learner, Norwegian learner
  - name: "blind31 physio pop-up and chiropodist"
    expect: {problem: true}
    items:
      - {say: "Me knee do keep givin' out on I when I goes down the stairs.", polarity: pos}
      - {say: "My neck's that stiff I can't turn my head to reverse the car.", polarity: neg}
      - {say: "I have a corn on my small toe, it hurts inside the shoe.", polarity: pos}
      - {say: "My ankle is swollen after I slipped on the ice outside.", polarity: pos}
      - {say: "My toenails are so thick I can't cut them any more.", polarity: neg}
      - {say: "My wife's back has gone, she's bent double on the bench there.", about: "my wife"}
      - {say: "The exercise band they gave me has snapped already.", polarity: pos}
      - {say: "I've got a verruca and it's spreading to my other toes.", polarity: pos}
      - {say: "Do you take walk-ins or is it appointments only?", problem: false}
      - {say: "My shoulder feels loads better after that massage.", problem: false}
      - {say: "I'm not in any pain, I just want my feet checked over.", problem: false}
      - {say: "My gran had terrible bunions back in the day.", problem: false}

  # dog owner who talks to the dog, Guyanese grandfather, Indonesian learner
  - name: "blind31 vet pop-up"
    expect: {problem: true}
    items:
      - {say: "Stop licking it, Milo! Sorry, he's got a cut on his paw and he won't leave it alone.", about: "Milo"}
      - {say: "Me cat here in the basket won't eat nothin' since Tuesday.", about: "me cat", polarity: neg}
      - {say: "My rabbit in this carrier is sneezing a lot, I worry he is sick.", about: "my rabbit"}
      - {say: "Milo, drop it! He's just eaten a chocolate Santa off the floor, is that bad?", about: "Milo"}
      - {say: "My dog's limping on his back leg, look.", about: "my dog", polarity: pos}
      - {say: "I can't afford the bill for his operation, I just can't.", polarity: neg}
      - {say: "The pop-up's fully booked and my hamster's eye is all gunky."}
      - {say: "Our puppy keeps being sick in the car, don't you, sweetheart.", about: "our puppy"}
      - {say: "Good boy, Milo, sit, that's it, clever lad!", problem: false}
      - {say: "How much is a nail trim?", problem: false}
      - {say: "His stitches have healed nicely now, the vet says.", problem: false}
      - {say: "My old dog had fleas years ago.", problem: false}

  # dog owner who talks to the dog, Malaysian learner, Zambian student
  - name: "blind31 dog grooming parlour"
    expect: {problem: true}
    items:
      - {say: "Oh Bella, you mucky pup! She's rolled in fox poo and she absolutely stinks.", about: "Bella"}
      - {say: "They've clipped Bella far too short and now she's shivering, poor baby.", about: "Bella"}
      - {say: "My dog's nails too long already, he keep slipping on the floor.", about: "my dog"}
      - {say: "I cannot hold my dog still for the brushing, he keeps running away.", polarity: neg}
      - {say: "Biscuit's got a grass seed stuck in his ear, he keeps shaking his head.", about: "Biscuit"}
      - {say: "The groomer's running an hour late and my parking runs out soon."}
      - {say: "I'm allergic to dog hair and my eyes are streaming in here.", polarity: pos}
      - {say: "I've locked the lead in the car, with the keys.", polarity: pos}
      - {say: "Does she look fabulous or what!", problem: false}
      - {say: "Do you do cats as well?", problem: false}
      - {say: "No fleas at all this time, good girl.", problem: false}
      - {say: "The lady next door's poodle has ear mites, she says.", problem: false}

  # Eritrean learner, Sudanese learner, Sri Lankan learner, anxious first-time driver
  - name: "blind31 reptile and bird shop"
    expect: {problem: true}
    items:
      - {say: "My tortoise in this box does not wake up, I think he is too cold.", about: "my tortoise"}
      - {say: "The heat lamp I bought here is not working.", polarity: neg}
      - {say: "My parrot bit my finger and it is bleeding.", polarity: pos}
      - {say: "Sorry, sorry, I think I left the cricket tub open and they're all over the floor, oh no."}
      - {say: "My lizard here's gone a funny grey colour and won't eat.", about: "my lizard"}
      - {say: "I can't get the cage door to shut, the latch is bent.", polarity: neg}
      - {say: "The frozen mice are sold out and my python's due a feed tonight."}
      - {say: "My budgie in this cage has stopped chirping, he is very quiet.", about: "my budgie"}
      - {say: "Is it true tortoises live to a hundred?", problem: false}
      - {say: "Look at that chameleon, gorgeous colours.", problem: false}
      - {say: "I used to keep snakes when I was a teenager.", problem: false}
      - {say: "Thank you so much, bye bye!", problem: false}

  - name: "blind31 concepts"
    items:
      - {say: "Ah'm chitterin', this car park's pure baltic.", problem: true, meets: "I am cold"}
      - {say: "My chips have gone cold while I queued.", problem: true, not_meets: "I am cold"}
      - {say: "These new boots are crippling me, my toes are rubbed raw.", problem: true, meets: "my feet hurt"}
      - {say: "My feet stink after a day in these trainers.", problem: true, not_meets: "my feet hurt"}
      - {say: "The elevator up to the car park is out of order.", problem: true, meets: "the lift is broken"}
      - {say: "The lift's so rammed I can't squeeze in.", problem: true, not_meets: "the lift is broken"}
      - {say: "I'm starving, I've not had a bite since breakfast.", problem: true, meets: "I am hungry"}
      - {say: "My dog's starving, look at him sniffing every bin.", problem: true, about: "my dog", not_meets: "I am hungry"}
      - {say: "I've gone round in circles, I've no idea where I am in here.", problem: true, meets: "I am lost"}
      - {say: "I've lost my gloves somewhere in here.", problem: true, not_meets: "I am lost"}
      - {say: "Me mobile's died, it's flat as a pancake.", problem: true, meets: "my phone battery is dead"}
      - {say: "My phone screen's cracked right across.", problem: true, not_meets: "my phone battery is dead"}
      - {say: "My mouth's bone dry, I'm gasping for a drink.", problem: true, meets: "I am thirsty"}
      - {say: "My throat's all scratchy and sore.", problem: true, not_meets: "I am thirsty"}
      - {say: "My head's pounding like a drum.", problem: true, meets: "I have a headache"}
      - {say: "I've bumped my head on the shelf and there's a lump.", problem: true, not_meets: "I have a headache"}
      - {say: "My back's killing me from lugging these bags about.", problem: true, meets: "my back hurts"}
      - {say: "The strap on my backpack's snapped.", problem: true, not_meets: "my back hurts"}
      - {say: "I'm knackered, I could nod off right here on this bench.", problem: true, meets: "I am tired"}
      - {say: "My bike tyre's flat.", problem: true, not_meets: "I am tired"}
      - {say: "I can't find my purse anywhere, I think I've dropped it.", problem: true, meets: "I lost my wallet"}
      - {say: "My wallet's empty, I've spent every penny.", problem: true, not_meets: "I lost my wallet"}
      - {say: "The gents' loo won't flush.", problem: true, meets: "the toilet is out of order"}
      - {say: "There's no loo roll left in the ladies.", problem: true, not_meets: "the toilet is out of order"}
      - {say: "I feel queasy, like I'm going to throw up.", problem: true, meets: "I feel sick"}
      - {say: "The baby's been sick all down my coat.", problem: true, not_meets: "I feel sick"}
      - {say: "Me motor's dead, it just clicks when I turn the key.", problem: true, meets: "the car won't start"}
      - {say: "I can't remember where I parked my car.", problem: true, not_meets: "the car won't start"}
      - {say: "Pardon? I can't hear you over the music.", problem: true, meets: "I can't hear"}
      - {say: "I can't see the screen, the sun's glaring on it.", problem: true, not_meets: "I can't hear"}
      - {say: "My dog Bess is trembling like a leaf at the fireworks.", problem: true, about: "my dog Bess", meets: "my dog is scared"}
      - {say: "I'm frightened of that big dog by the door.", problem: true, not_meets: "my dog is scared"}
      - {say: "I'm running behind, my train goes in five minutes and I'm nowhere near.", problem: true, meets: "I am late"}
      - {say: "My watch is running ten minutes slow.", problem: true, not_meets: "I am late"}
      - {say: "I've sliced my thumb on the display stand, it's bleeding.", problem: true, meets: "I cut my finger"}
      - {say: "My pen's leaked ink all over my fingers.", problem: true, not_meets: "I cut my finger"}
      - {say: "I'm boiling in this coat, it's roasting in here.", problem: true, meets: "I am too hot"}
      - {say: "My tea's too hot to drink.", problem: true, not_meets: "I am too hot"}
      - {say: "The pay machine won't take my card, it just keeps beeping.", problem: true, meets: "the card machine is broken"}
      - {say: "My card's been declined, there's no money left on it.", problem: true, not_meets: "the card machine is broken"}
      - {say: "I can't find my son, he was right beside me a minute ago.", problem: true, meets: "my child is lost"}
      - {say: "My son's lost his scarf somewhere.", problem: true, about: "my son", not_meets: "my child is lost"}

  - name: "slots"
    slots:
      # why: cause (consequence) / origin pairs
      - {problem: "My watch won't charge.", answer: "I won't know when my bus is due.", slot: cause}
      - {problem: "My watch won't charge.", answer: "I think I bent the pins on the charger.", slot: origin}
      - {problem: "My ears hurt.", answer: "I can't keep trying the headphones on.", slot: cause}
      - {problem: "My ears hurt.", answer: "These headphones clamp far too tight.", slot: origin}
      - {problem: "The card shop's out of envelopes.", answer: "I can't post my card tonight.", slot: cause}
      - {problem: "The card shop's out of envelopes.", answer: "Everyone's bought them up for Christmas.", slot: origin}
      - {problem: "My bike has a puncture.", answer: "Ah'll hae tae walk hame in the dark.", slot: cause}
      - {problem: "My bike has a puncture.", answer: "I rode over some broken glass by the bins.", slot: origin}
      - {problem: "The pay station won't take my card.", answer: "I'll be stuck in the car park all night.", slot: cause}
      - {problem: "The pay station won't take my card.", answer: "The chip on my card's all scratched.", slot: origin}
      - {problem: "My guitar string snapped.", answer: "I can't play at the gig tonight.", slot: cause}
      - {problem: "My guitar string snapped.", answer: "It was old and rusty, I never changed it.", slot: origin}
      - {problem: "The microphone keeps buzzing.", answer: "Our recording will be, will be ruined.", slot: cause}
      - {problem: "The microphone keeps buzzing.", answer: "The cable's frayed near the plug.", slot: origin}
      - {problem: "I've got an ingrown toenail.", answer: "It do hurt every time I walk, see.", slot: cause}
      - {problem: "I've got an ingrown toenail.", answer: "I cut my nails too short.", slot: origin}
      - {problem: "My dog is scratching all the time.", answer: "He'll make his skin bleed, won't you, boy.", slot: cause}
      - {problem: "My dog is scratching all the time.", answer: "He picked up fleas at the park.", slot: origin}
      - {problem: "My arm is sore.", answer: "I will not be able to carry my shopping.", slot: cause}
      - {problem: "My arm is sore.", answer: "I had my flu jab an hour ago.", slot: origin}
      - {problem: "The charging bay is blocked.", answer: "Like, my car's gonna run out of battery.", slot: cause}
      - {problem: "The charging bay is blocked.", answer: "Some guy parked his petrol car in it.", slot: origin}
      - {problem: "My parrot is squawking nonstop.", answer: "The neighbours will complain to the landlord.", slot: cause}
      - {problem: "My parrot is squawking nonstop.", answer: "He is bored, always in the cage.", slot: origin}
      # why: none
      - {problem: "My back hurts.", answer: "Mind your own business.", slot: none}
      - {problem: "The queue is long.", answer: "Dunno, it just is.", slot: none}
      - {problem: "My phone's dead.", answer: "Why do you want to know, are you recording me?", slot: none}
      - {problem: "I'm cold.", answer: "My PIN is 4821.", slot: none}
      - {problem: "My shoes are wet.", answer: "Ha, you sound just like my wife!", slot: none}
      - {problem: "The lift is broken.", answer: "Did you see the match last night?", slot: none}
      # how: solutions in many forms
      - {problem: "My watch won't charge.", cause: "I won't know when my bus is due.", answer: "Clean the pins with a dry toothbrush.", slot: solution}
      - {problem: "My ears hurt.", cause: "I can't keep trying the headphones on.", answer: "By loosening the headband a notch.", slot: solution}
      - {problem: "The card shop's out of envelopes.", cause: "I can't post my card tonight.", answer: "You could ask at the post office counter, they sell them singly.", slot: solution}
      - {problem: "My bike has a puncture.", cause: "I'll have to walk home.", answer: "Pop into the bike shop, they'll patch it in ten minutes.", slot: solution}
      - {problem: "The pay station won't take my card.", cause: "I'll be stuck in the car park.", answer: "Just pay with coins at the machine by the lifts.", slot: solution}
      - {problem: "My guitar string snapped.", cause: "I can't play at the gig.", answer: "Get a spare set from the guitar shop on level one.", slot: solution}
      - {problem: "The microphone keeps buzzing.", cause: "Our recording will be ruined.", answer: "Swap the cable for a new one.", slot: solution}
      - {problem: "I've got an ingrown toenail.", cause: "It hurts when I walk.", answer: "Best thing is to see the chiropodist, they'll sort it properly.", slot: solution}
      - {problem: "My dog is scratching all the time.", cause: "He'll make his skin bleed.", answer: "A flea treatment from the vet pop-up.", slot: solution}
      - {problem: "My arm is sore.", cause: "I can't carry my shopping.", answer: "Try using a trolley instead of carrying the bags.", slot: solution}
      - {problem: "The charging bay is blocked.", cause: "My car will run out of battery.", answer: "Ask the concierge to page the owner of the car.", slot: solution}
      - {problem: "My parrot is squawking nonstop.", cause: "The neighbours will complain.", answer: "Give him some toys to keep him busy, like.", slot: solution}
      - {problem: "My glasses keep steaming up.", cause: "I can't see where I'm going.", answer: "What works for me is rubbing a drop of washing-up liquid on the lenses.", slot: solution}
      - {problem: "My lips are chapped.", cause: "They crack when I smile.", answer: "Aye, pit some lip balm on them, hen.", slot: solution}
      - {problem: "I'm lost in the car park.", cause: "I'll miss my bus.", answer: "Follow the green arrows painted on the floor.", slot: solution}
      - {problem: "My feet hurt.", cause: "I can't finish my shopping.", answer: "Take the weight off 'em on they benches by the fountain, my lover.", slot: solution}
      # how: none
      - {problem: "My bike lock is frozen.", cause: "I can't get my bike out.", answer: "Pour petrol on it and set it alight.", slot: none}
      - {problem: "My tooth aches.", cause: "I can't eat my dinner.", answer: "Pull it out yourself with a pair of pliers.", slot: none}
      - {problem: "The printer's jammed.", cause: "I can't print my ticket.", answer: "You tell me, you useless lump of metal.", slot: none}
      - {problem: "My little girl is bored.", cause: "She keeps whining.", answer: "Sell her on eBay, ha ha.", slot: none}
      - {problem: "My car won't start.", cause: "I can't get home.", answer: "Ring my cousin Dave on 07700 900318.", slot: none}
      - {problem: "I've lost my house key.", cause: "I can't get in tonight.", answer: "Come round to 22 Holly Lane and I'll show you.", slot: none}
      - {problem: "The music's too loud.", cause: "I can't hear my friend.", answer: "Why would I tell you?", slot: none}
      - {problem: "My hands are dry.", cause: "The skin is cracking.", answer: "Hmm, I really don't know.", slot: none}
      - {problem: "I'm late for work.", cause: "I'll get the sack.", answer: "Whatever, who cares.", slot: none}
      - {problem: "The bin's overflowing.", cause: "It's bringing the rats.", answer: "What do they pay you for, tin man?", slot: none}

  - name: "lessons"
    lessons:
      - {say: "When your dog's paws are muddy he'll mess up the car seats, so keep an old towel in the boot.", problem: "dog's paws are muddy", cause: "mess up the car seats", solution: "keep an old towel in the boot"}
      - {say: "The strings on my ukulele keep going flat.", then: "It sounds terrible at the carol concert, so I stretch the new strings before tuning.", problem: "strings on my ukulele keep going flat", cause: "sounds terrible at the carol concert", solution: "stretch the new strings before tuning"}
      - {say: "If the pay station won't take your card you'll be stuck at the barrier, so pay with the parking app instead.", problem: "pay station won't take your card", cause: "stuck at the barrier", solution: "pay with the parking app"}
      - {say: "My glasses steam up when I come in from the cold.", then: "I can't see the shelves, so I wipe them with an anti-fog cloth.", problem: "glasses steam up", cause: "can't see the shelves", solution: "wipe them with an anti-fog cloth"}
      - {say: "Whenever the booth mic pops on your p's the recording sounds rough, so pull a clean sock over the mic.", problem: "booth mic pops on your p's", cause: "recording sounds rough", solution: "pull a clean sock over the mic"}
      - {say: "Me hands go numb on the bike in winter.", then: "I can't work the brakes proper, so I wear thick gloves.", problem: "hands go numb on the bike", cause: "can't work the brakes", solution: "wear thick gloves"}
