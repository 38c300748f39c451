# Language evaluation set "blind18".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and /work/main/docs/dialogue-suite-format.md;
# no code, data, lexicons, tests or other evaluation sets of the project were read, and the system was not run.
# Every utterance was written from scratch as people really talk, not from any word list.
#
# Settings (none used by earlier sets): pet shop and aquarium, bike repair stand, bowling alley,
#   nail bar and barber, photo booth, key cutting and shoe repair, toy shop demo, bakery,
#   sushi conveyor, cloakroom and lost property, gift-wrapping station, mobility scooter hire,
#   optician and hat shop, carol concert and Santa's grotto queue, perfume counter, phone shop,
#   florist, charity shop, prayer room, amusement arcade.
# Speakers: elderly shoppers, children and parents, teenagers texting (no apostrophes, "u", "rn", "ngl"),
#   a wheelchair user, a guide-dog owner, learners of English (Spanish, Chinese, Arabic, Romanian),
#   regional British (Brummie, Scouse, Cornish, Essex, Lancashire), South African, Canadian, Indian
#   and Kenyan English; typos, hedges, rambling, politeness, sarcasm, companions' troubles.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with them, here and now,
#                    of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble already over or
#                    averted, trouble of someone absent or long ago, figurative trouble words, negated trouble
#                    ("nothing wrong"), facts nobody is troubled by, thanks and goodbyes.
#   about:    whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working), pos otherwise; only where clear.
#   concepts: meets = a concept the utterance's problem is an instance of; not_meets = a near miss it must not be taken for.
#   slots:    answer to "Why is that a problem?" (no cause given): cause = consequence, origin = where it came from,
#             none = refusal/joke/insult/private info/unrelated/dunno/question.
#             With a cause given, the answer to "How can it be solved?": solution = a fix, none = as above
#             (and harmful "fixes").
#   lessons:  one sentence (or two turns with `then`) teaching a whole problem/cause/solution.

sections:
  - name: "blind18 pet shop and aquarium"
    expect: {problem: true}
    items:
      - {say: "Sorry to bother you, but the dog won't stop panting, I think he's too hot in here.", about: "the dog"}
      - {say: "The fish I bought last week keep dying and I don't know why.", polarity: pos}
      - {say: "Our old cat had fleas for years, bless her, she's long gone now.", problem: false}
      - {say: "My guide dog won't settle, all the squeaky toys in here are sending him daft.", about: "my guide dog", polarity: neg}
      - {say: "Where do you keep the frozen bloodworms?", problem: false}
      - {say: "I can't find a lead that fits my puppy, they're all too big.", polarity: neg}
      - {say: "The kittens in the window are absolutely killing me, they're so cute!", problem: false}
      - "my hamster got out of its box somewhere near the till and im freaking out"
      - {say: "Nothing's wrong with the tank, I just fancy a bigger one.", problem: false}
      - {say: "The water in my tank has gone all cloudy and green.", polarity: pos}
      - {say: "My sister's rabbit has got mites, she was telling me on the phone last night.", problem: false}
      - {say: "Excuse me, my son's been nipped by the gerbil and his finger's bleeding.", about: "my son"}
      - {say: "The turtle was poorly but the vet sorted him out, he's right as rain now.", problem: false}
      - {say: "Do you reckon goldfish get lonely?", problem: false}
      - {say: "I've got fish food all over my coat and it stinks.", polarity: pos}

  - name: "blind18 bike repair stand"
    expect: {problem: true}
    items:
      - {say: "Me back tyre's gone flat again, that's the third time this week, bab.", polarity: pos}
      - {say: "My brakes won't grip when it's wet.", polarity: neg}
      - {say: "Got a puncture on the way in but the lads here patched it up in two minutes, top service.", problem: false}
      - {say: "The gears keep clicking and jumping whenever I go up a hill.", polarity: pos}
      - {say: "How much is it for a full service?", problem: false}
      - {say: "I'm not having any trouble with the bike, I just want a bell for it.", problem: false}
      - {say: "I can't get my kid's stabilisers off, the bolts have rusted solid.", polarity: neg}
      - "ngl my bike lock is jammed and i cant get my bike out rn"
      - {say: "My granddad used to fix bikes in his shed back in the fifties, he'd have loved this place.", problem: false}
      - {say: "The chain's covered in rust and it squeaks like anything.", polarity: pos}
      - {say: "Cycling in this morning was brutal, that hill nearly killed me, but I made it and I feel great now!", problem: false}
      - {say: "My daughter's scraped her knee falling off her bike just outside, she's in tears.", about: "my daughter"}
      - {say: "Your mechanic is a wizard, he's a proper lifesaver.", problem: false}
      - "Sorry, the saddle is too high and my feet don't reach the ground."
      - {say: "The bike broke down on my husband in Spain last summer, he had to push it for miles.", problem: false}

  - name: "blind18 bowling alley"
    expect: {problem: true}
    items:
      - {say: "These shoes are two sizes too big, I keep slipping about.", polarity: pos}
      - {say: "We absolutely smashed it, three strikes in a row!", problem: false}
      - "My fingers are stuck in the ball, I can't get them out!"
      - {say: "Oi, the lane's broken, the pins won't reset.", polarity: neg}
      - {say: "Our team got destroyed last week, but who cares, it's just for a laugh.", problem: false}
      - {say: "My little boy can't lift the ball, it's too heavy for him.", about: "my little boy", polarity: neg}
      - {say: "Is there a lane with the bumpers up for kids?", problem: false}
      - "The scoreboard's showing someone else's name and all our scores have gone."
      - {say: "I'm rubbish at this but I'm having a right laugh.", problem: false}
      - {say: "Me wrist is killing me from chucking that ball, la.", polarity: pos}
      - {say: "No problems at all, the lane's grand, ta.", problem: false}
      - "The music's that loud I can't hear me mates."
      - {say: "My brother-in-law did his back in bowling, but that was years ago.", problem: false}
      - {say: "We've been waiting forty minutes for a lane and the kids are starving.", polarity: pos}
      - {say: "That was a killer game, mate, well played.", problem: false}

  - name: "blind18 nail bar and barber"
    expect: {problem: true}
    items:
      - {say: "The barber's cut my fringe way too short and I look ridiculous.", polarity: pos}
      - "My nails are still wet and I can't get my purse out of my bag."
      - {say: "The girl did a killer job on my nails, look at these!", problem: false}
      - {say: "Ow, I think the clippers have nicked my ear, it's bleeding.", polarity: pos}
      - {say: "Can I get a beard trim without booking?", problem: false}
      - {say: "My nail's snapped right down to the quick and it really stings.", polarity: pos}
      - {say: "I used to hate my curly hair as a kid, but I love it now.", problem: false}
      - "my eyebrows r uneven ngl i look so weird rn"
      - {say: "My mum had a bad reaction to gel nails once, years back.", problem: false}
      - {say: "Excuse me, the smell of the acrylic is making me feel sick.", polarity: pos}
      - {say: "There's nothing wrong with my hair, I just fancy a change.", problem: false}
      - {say: "My son won't sit still for his haircut, he's screaming the place down.", about: "my son", polarity: neg}
      - {say: "Cheers, mate, best fade I've had in years.", problem: false}
      - {say: "Sorry, the dye is burning my scalp a bit, is that normal?", polarity: pos}
      - {say: "Apparently beards are going out of fashion this year.", problem: false}

  - name: "blind18 photo booth"
    expect: {problem: true}
    items:
      - "The photo booth took my money and didn't print anything."
      - {say: "Those photos came out a treat, we look gorgeous.", problem: false}
      - {say: "My eyes are shut in every single picture.", polarity: pos}
      - {say: "The stool won't go any higher and I'm cut off at the chin.", polarity: neg}
      - {say: "Does it do passport photos?", problem: false}
      - "The screen's in Welsh and I can't work out how to change it."
      - {say: "The booth jammed earlier but a man came and fixed it, all good now.", problem: false}
      - {say: "My passport photo keeps getting rejected because of the glare on my glasses.", polarity: pos}
      - {say: "Nothing's gone wrong, I just want a second copy.", problem: false}
      - {say: "My wheelchair won't fit through the curtain, the gap's too narrow.", polarity: neg}
      - {say: "My cousin's wedding photos all came out blurry, she was gutted.", problem: false}
      - "It only takes coins and I've only got my card on me."
      - {say: "Say cheese! Haha, this is brilliant.", problem: false}
      - {say: "We're in stitches looking at these pictures.", problem: false}

  - name: "blind18 key cutting and shoe repair"
    expect: {problem: true}
    items:
      - {say: "The heel's come off my boot and I've got to walk all the way back to the bus.", polarity: pos}
      - {say: "The spare key you cut yesterday doesn't turn in my front door.", polarity: neg}
      - {say: "My zip broke last month but the cobbler here put a new one in, brilliant job.", problem: false}
      - "I've locked myself out of my car and the keys are sat on the front seat."
      - {say: "How long does it take to resole a pair of brogues?", problem: false}
      - {say: "My shoe's let water in and my sock's soaked right through.", polarity: pos}
      - {say: "Don't worry, there's no rush on the keys, I'm not going anywhere.", problem: false}
      - {say: "Sorry, my key's snapped off in the lock of my locker.", polarity: pos}
      - {say: "My dad was a cobbler in Lagos, he taught me to stitch leather.", problem: false}
      - {say: "The strap on my sandal keeps coming undone.", polarity: pos}
      - {say: "These boots are killing it this season, everyone's got them.", problem: false}
      - {say: "My dog's chewed my only car key and now it won't open the door.", polarity: neg}
      - {say: "Ta very much, love, see you next week.", problem: false}
      - {say: "My nan's with me and the heel on her shoe is wobbling, she's scared she'll fall.", about: "my nan"}
      - {say: "Keys cut while you wait, that's handy to know.", problem: false}

  - name: "blind18 toy shop demo"
    expect: {problem: true}
    items:
      - {say: "My daughter's crying because the demo drone landed on her head.", about: "my daughter"}
      - {say: "The kids are having a whale of a time with the robot dog!", problem: false}
      - {say: "The remote control car won't respond to any of the buttons.", polarity: neg}
      - {say: "Is this one suitable for a three-year-old?", problem: false}
      - {say: "I think my son's swallowed a bit of the slime, he's coughing.", about: "my son"}
      - {say: "My nephew broke his train set last Christmas, poor lamb.", problem: false}
      - {say: "I can't hear the demo man over all the squeaky toys.", polarity: neg}
      - {say: "Sorry, the bubble machine has soaked my coat.", polarity: pos}
      - {say: "That toy is wicked, it's well sick!", problem: false}
      - "My twins are fighting over the last unicorn and I can't calm them down."
      - {say: "Thank goodness, the batteries were only flat, it works now.", problem: false}
      - "The instructions for this construction kit are only in German."
      - {say: "No, no, nothing's broken, he just keeps pressing it to hear the noise.", problem: false}
      - "I've lost my little boy, he was right here at the Lego table a minute ago!"
      - {say: "The queue for the demo is long but we don't mind, we're in no hurry.", problem: false}

  - name: "blind18 bakery"
    expect: {problem: true}
    items:
      - "They've run out of gluten-free bread and I'm coeliac."
      - {say: "These cinnamon buns are to die for!", problem: false}
      - {say: "I've dropped my cake box and the gateau's all squashed.", polarity: pos}
      - {say: "What time do you bake the sourdough?", problem: false}
      - {say: "Sorry, love, I can't carry all these loaves and my walking stick at once.", polarity: neg}
      - {say: "We had a problem with the birthday cake order last year, but this year it came out perfect.", problem: false}
      - {say: "Excuse me, my son is allergic to nuts and there's no label on these biscuits.", about: "my son"}
      - {say: "The bread isn't stale at all, it's lovely and fresh.", problem: false}
      - "The coffee machine in here is broke and I'm gagging for a cuppa, babe."
      - {say: "My husband burnt the mince pies at home, he's just texted me a photo, ha.", problem: false}
      - {say: "I've got icing all down my jumper.", polarity: pos}
      - {say: "Blimey, the queue went down in no time, brilliant.", problem: false}
      - {say: "Perdón, I cannot find the bread without sugar, my mother is diabetic and she is here with me.", about: "my mother"}
      - {say: "I'm stuffed, that was gorgeous.", problem: false}
      - {say: "This pasty's too hot, I've burnt my tongue, proper stinging it is.", polarity: pos}

  - name: "blind18 sushi conveyor"
    expect: {problem: true}
    items:
      - "The plates are going round too fast and I can't grab any."
      - {say: "The salmon nigiri is killer, honestly.", problem: false}
      - {say: "Sorry, I not understand which colour plate is which price.", polarity: neg}
      - {say: "Too much wasabi! My nose is on fire!", polarity: pos}
      - {say: "Can you eat sushi when you're pregnant?", problem: false}
      - {say: "My daughter has knocked soy sauce all over her new dress.", about: "my daughter"}
      - {say: "I was worried about eating raw fish but it turned out fine.", problem: false}
      - "The tablet for ordering keeps freezing."
      - {say: "My friend choked on a fishbone once in Osaka, long time ago.", problem: false}
      - {say: "I'm vegan and there's nothing on this belt I can eat.", polarity: neg}
      - {say: "Nobody's complaining, the service is spot on.", problem: false}
      - {say: "My chopsticks keep slipping and the rice falls apart.", polarity: pos}
      - {say: "Arigato! That was delicious, bye now.", problem: false}
      - "The belt's stopped and the chef's nowhere to be seen."
      - {say: "The place is on fire tonight, every seat's taken!", problem: false}

  - name: "blind18 cloakroom and lost property"
    expect: {problem: true}
    items:
      - "I've lost my cloakroom ticket and the attendant won't give me my coat."
      - {say: "Someone's taken my coat by mistake and left theirs.", polarity: pos}
      - {say: "I lost my purse here last week but somebody handed it in, bless them.", problem: false}
      - {say: "Where is lost property, please?", problem: false}
      - {say: "My son's left his inhaler somewhere in the centre and he's wheezing.", about: "my son"}
      - {say: "I can't find my hearing aid, I think it fell out by the fountain.", polarity: neg}
      - {say: "My auntie lost her wedding ring in Blackpool in 1987.", problem: false}
      - {say: "Me brolly's gone walkabout and it's chucking it down outside.", polarity: pos}
      - {say: "I've not lost anything, I'm just handing in a glove I found.", problem: false}
      - {say: "The cloakroom's closed and my bags weigh a ton.", polarity: pos}
      - {say: "Cheers, that's my scarf! You're a star.", problem: false}
      - {say: "My phone's not been handed in and all my tickets for tonight are on it.", polarity: neg}
      - {say: "I'm losing my mind with excitement, the show starts in ten minutes!", problem: false}
      - {say: "Sorry, the harness for my guide dog is in a bag I left here and I can't find it.", polarity: neg}
      - {say: "Do people leave a lot of umbrellas here?", problem: false}

  - name: "blind18 gift-wrapping station"
    expect: {problem: true}
    items:
      - {say: "The paper keeps ripping at the corners.", polarity: pos}
      - {say: "I'm torn between the red paper and the gold.", problem: false}
      - "I've run out of sellotape halfway through."
      - {say: "The ribbon won't curl, it just goes flat.", polarity: neg}
      - {say: "Do you wrap for free if I bought it here?", problem: false}
      - {say: "I wrapped everything last night, thank God, I'm all done.", problem: false}
      - {say: "I can't wrap this bike, it's a totally weird shape.", polarity: neg}
      - {say: "My wife's hopeless at wrapping, she's at home doing it now, bless her.", problem: false}
      - {say: "I've got glue all over my fingers and it won't come off.", polarity: neg}
      - {say: "The queue for wrapping is massive and my bus goes in ten minutes.", polarity: pos}
      - {say: "Wrapping presents is my favourite bit of Christmas.", problem: false}
      - {say: "My grandson's helping and he's cut the paper too short.", polarity: pos}
      - {say: "The present isn't fragile, don't worry about it.", problem: false}
      - "Oops, I've wrapped the wrong present and the tag's already on."
      - {say: "You've saved my bacon with this wrapping station, honestly.", problem: false}

  - name: "blind18 mobility scooter hire"
    expect: {problem: true}
    items:
      - "The scooter keeps beeping and won't move."
      - {say: "I can't reach the lift button from my wheelchair.", polarity: neg}
      - {say: "The scooter was great, thank you, I've had a lovely day out.", problem: false}
      - {say: "The battery light's flashing red and I'm only halfway round.", polarity: pos}
      - {say: "Can I book a scooter for next Saturday?", problem: false}
      - {say: "My husband's knees have gone, he can't walk another step.", about: "my husband", polarity: neg}
      - {say: "My mum used one of these before she passed, it gave her such freedom.", problem: false}
      - {say: "The basket's too small for my shopping bags.", polarity: pos}
      - {say: "I got stuck at the ramp but a nice lad pushed me up, no harm done.", problem: false}
      - {say: "The shop doors are too heavy for me to open from the chair.", polarity: pos}
      - {say: "Nothing's the matter, I'm just waiting for my daughter.", problem: false}
      - {say: "This thing's going too fast, I can't slow it down!", polarity: neg}
      - {say: "I'm flying on this scooter, it's the best!", problem: false}
      - {say: "The steering's pulling to the left and I keep bumping into things.", polarity: pos}
      - {say: "Does the hire include a rain cover?", problem: false}

  - name: "blind18 optician and hat shop"
    expect: {problem: true}
    items:
      - {say: "My glasses keep sliding down my nose.", polarity: pos}
      - {say: "I've sat on my glasses and one of the arms has snapped.", polarity: pos}
      - {say: "My new varifocals are brilliant, I can see everything!", problem: false}
      - {say: "I can't read the menu boards without my reading glasses.", polarity: neg}
      - {say: "What time is my eye test, please?", problem: false}
      - {say: "This hat's too tight and it's giving me a headache.", polarity: pos}
      - {say: "I had an eye infection last month but it's cleared up.", problem: false}
      - {say: "My contact lens has folded up under my eyelid and it hurts.", polarity: pos}
      - {say: "My brother back in Nairobi needs new glasses, he was saying.", problem: false}
      - "Ay, the wind blew my hat off outside and I can't find it."
      - {say: "I've got my eye on that trilby, it's lovely.", problem: false}
      - {say: "My daughter's got something in her eye and she won't stop rubbing it.", about: "my daughter"}
      - {say: "My eyesight hasn't got worse at all, the test was perfect.", problem: false}
      - {say: "My glasses steam up every time I come in from the cold.", polarity: pos}
      - {say: "That bowler hat looks mad on you, in a good way!", problem: false}

  - name: "blind18 carol concert and Santa's grotto queue"
    expect: {problem: true}
    items:
      - {say: "I can't see the singers over all these heads.", polarity: neg}
      - {say: "My little girl's getting restless in the Santa queue.", about: "my little girl"}
      - {say: "The carols were beautiful, I had a right good cry.", problem: false}
      - {say: "Sorry, my hearing aid keeps whistling with the speakers.", polarity: pos}
      - {say: "Is Santa here every day until Christmas Eve?", problem: false}
      - {say: "My son's only got a T-shirt on and he's shivering in this queue.", about: "my son"}
      - {say: "My sister's kids were terrified of Santa last year, ha.", problem: false}
      - "We've been queuing for an hour and the grotto's just shut for lunch."
      - {say: "I'm not bothered about the wait, honestly, it's part of the fun.", problem: false}
      - {say: "My granddad can't stand for this long, his legs are giving way.", about: "my granddad", polarity: neg}
      - {say: "Santa was worried he'd be late, but the elves saved the day, that's the story anyway.", problem: false}
      - {say: "The carol sheet's printed so small I can't read the words.", polarity: neg}
      - {say: "The grotto is ace, my boy loved it!", problem: false}
      - {say: "ugh i cant find my mum in this crowd and my phones dead", polarity: neg}
      - {say: "Merry Christmas, and thanks for everything!", problem: false}

  - name: "blind18 perfume counter, phone shop, florist, charity shop, prayer room and arcade"
    expect: {problem: true}
    items:
      - {say: "After all these perfumes I can't smell anything any more.", polarity: neg}
      - {say: "This perfume is a killer, my wife will love it.", problem: false}
      - {say: "My phone screen's cracked and it's cutting my finger.", polarity: pos}
      - {say: "Have you got this one in a smaller bottle?", problem: false}
      - {say: "The flowers I bought this morning are already drooping.", polarity: pos}
      - {say: "Someone's donated a lovely wool coat to the charity shop, what a bargain.", problem: false}
      - {say: "Excuse me, the tap in the prayer room isn't working and I need to wash before I pray.", polarity: neg}
      - {say: "I had no signal all morning but it's come back now.", problem: false}
      - {say: "The claw machine has eaten three quid and given me nothing.", polarity: pos}
      - {say: "I'm not after anything in particular, just having a browse.", problem: false}
      - {say: "My son's stuck in the tube at the top of the soft play and he's panicking.", about: "my son"}
      - {say: "The arcade's so loud it's mental, love it!", problem: false}

  - name: "blind18 concepts"
    items:
      - {say: "My hands are like blocks of ice in here.", problem: true, meets: "I am cold"}
      - {say: "My tea's gone stone cold while I was queuing.", problem: true, not_meets: "I am cold"}
      - {say: "Me feet are throbbing after all that walking round.", problem: true, meets: "my feet hurt"}
      - {say: "My back's aching from carrying all these bags.", problem: true, not_meets: "my feet hurt"}
      - {say: "I've no idea where I am, all these corridors look the same.", problem: true, meets: "I am lost"}
      - {say: "I've lost my gloves somewhere.", problem: true, not_meets: "I am lost"}
      - {say: "My mobile's about to die, it's on two percent.", problem: true, meets: "my phone battery is flat"}
      - {say: "The battery in my hearing aid has gone dead.", problem: true, not_meets: "my phone battery is flat"}
      - {say: "I'm starving, I haven't eaten since breakfast.", problem: true, meets: "I am hungry"}
      - {say: "The dog's starving, he's not had his tea yet.", problem: true, about: "the dog", not_meets: "I am hungry"}
      - {say: "My mouth's as dry as a bone.", problem: true, meets: "I am thirsty"}
      - {say: "My skin's gone really dry with all the heating in here.", problem: true, not_meets: "I am thirsty"}
      - {say: "I've completely forgotten where I parked.", problem: true, meets: "I can't find my car"}
      - {say: "I can't find my car keys, they're not in my bag.", problem: true, not_meets: "I can't find my car"}
      - {say: "I can't see my little boy anywhere, he was right here!", problem: true, meets: "my child is lost"}
      - {say: "My son's lost his scarf again.", problem: true, not_meets: "my child is lost"}
      - {say: "The shutters are already down on the shop I wanted.", problem: true, meets: "the shop is closed"}
      - {say: "The shop's open but they've sold out of what I came for.", problem: true, not_meets: "the shop is closed"}
      - {say: "I'm boiling in this coat.", problem: true, meets: "I am too hot"}
      - {say: "My soup's too hot to eat.", problem: true, not_meets: "I am too hot"}
      - {say: "It's chucking it down out there and I've no brolly.", problem: true, meets: "it is raining"}
      - {say: "The roof's leaking all over the shoe racks.", problem: true, not_meets: "it is raining"}
      - {say: "One of the lenses has popped out of my specs.", problem: true, meets: "my glasses are broken"}
      - {say: "My glasses are all smeared and I can't get them clean.", problem: true, not_meets: "my glasses are broken"}
      - {say: "My head's pounding.", problem: true, meets: "I have a headache"}
      - {say: "I've got a raging toothache.", problem: true, not_meets: "I have a headache"}
      - {say: "I'm knackered, I can barely keep my eyes open.", problem: true, meets: "I am tired"}
      - {say: "The tyres on the pushchair are worn out.", problem: true, not_meets: "I am tired"}
      - {say: "These shopping bags weigh a ton.", problem: true, meets: "my bag is too heavy"}
      - {say: "My bag's too small for all this stuff.", problem: true, not_meets: "my bag is too heavy"}
      - {say: "It's so loud in here I can't make out a word you're saying.", problem: true, meets: "I can't hear"}
      - {say: "I can't see the screen from where I'm standing.", problem: true, not_meets: "I can't hear"}
      - {say: "There's nothing to do while I wait, I'm going out of my mind.", problem: true, meets: "I am bored"}
      - {say: "I'm so sleepy after that big lunch.", problem: true, not_meets: "I am bored"}
      - {say: "i am skint, i have not got a penny on me", problem: true, meets: "I have no money"}
      - {say: "I haven't got a coin for the trolley, only notes.", problem: true, not_meets: "I have no money"}
      - {say: "The dog's trembling, all the noise is frightening him.", problem: true, about: "the dog", meets: "my dog is scared"}
      - {say: "The dog's shaking because he got soaked in the rain.", problem: true, about: "the dog", not_meets: "my dog is scared"}
      - {say: "I feel queasy, I think it was the prawns.", problem: true, meets: "I feel sick"}
      - {say: "I'm sick of waiting in this queue.", problem: true, not_meets: "I feel sick"}

slots:
  # "Why is that a problem?" -- consequence (cause) versus where it came from (origin) versus nothing usable.
  - {problem: "My glasses keep sliding down my nose.", answer: "I can't read the price tags.", slot: cause}
  - {problem: "My glasses keep sliding down my nose.", answer: "The little screws in the hinges have worked loose.", slot: origin}
  - {problem: "The paper keeps ripping at the corners.", answer: "The present'll look a right mess.", slot: cause}
  - {problem: "The paper keeps ripping at the corners.", answer: "It's cheap paper, it's far too thin.", slot: origin}
  - {problem: "My son is getting restless in the queue.", answer: "He'll kick off before we even see Santa.", slot: cause}
  - {problem: "My son is getting restless in the queue.", answer: "He's been up since five o'clock this morning.", slot: origin}
  - {problem: "The photo booth ate my coins.", answer: "Then I've got no photo for my passport form.", slot: cause}
  - {problem: "The photo booth ate my coins.", answer: "I think the slot's jammed with a bent coin.", slot: origin}
  - {problem: "My phone's nearly dead.", answer: "I won't be able to ring my daughter to pick me up.", slot: cause}
  - {problem: "My phone's nearly dead.", answer: "I forgot to charge it last night.", slot: origin}
  - {problem: "My back tyre's flat.", answer: "I can't cycle home.", slot: cause}
  - {problem: "My back tyre's flat.", answer: "I rode over some broken glass by the bus stop.", slot: origin}
  - {problem: "I can't smell the perfumes any more.", answer: "I'll end up buying the wrong one.", slot: cause}
  - {problem: "I can't smell the perfumes any more.", answer: "It's from sniffing about twenty of them in a row.", slot: origin}
  - {problem: "These bowling shoes are rubbing.", answer: "I'm gonna get a massive blister.", slot: cause}
  - {problem: "These bowling shoes are rubbing.", answer: "They gave me a size too small.", slot: origin}
  - {problem: "The sushi goes past too fast.", answer: "I will be still hungry.", slot: cause}
  - {problem: "The sushi goes past too fast.", answer: "I think the chef put the belt speed too high.", slot: origin}
  - {problem: "My hearing aid is whistling.", answer: "I can't hear my granddaughter singing.", slot: cause}
  - {problem: "My hearing aid is whistling.", answer: "Ha, maybe it wants to join in with the carols!", slot: none}
  - {problem: "The scooter won't move.", answer: "Mind your own business.", slot: none}
  - {problem: "I've lost my cloakroom ticket.", answer: "What's it to you?", slot: none}
  - {problem: "I've lost my cloakroom ticket.", answer: "They won't give me my coat back without it.", slot: cause}
  - {problem: "The flowers are drooping.", answer: "They'll be dead before my mum's birthday.", slot: cause}
  - {problem: "The flowers are drooping.", answer: "dunno tbh", slot: none}
  - {problem: "The flowers are drooping.", answer: "The shop had them sat in the sunny window all morning.", slot: origin}
  - {problem: "My key won't turn.", answer: "My number's 07700 900382, ring me and I'll explain.", slot: none}
  - {problem: "My key won't turn.", answer: "The bloke cut it a bit wonky.", slot: origin}
  - {problem: "My key won't turn.", answer: "I'm locked out of my flat.", slot: cause}
  - {problem: "The gluten-free bread has run out.", answer: "I'll have nothing to eat for my lunch.", slot: cause}
  - {problem: "The gluten-free bread has run out.", answer: "Everyone's panic-buying before Christmas.", slot: origin}
  - {problem: "The claw machine keeps dropping the teddy.", answer: "They set the claws loose so nobody ever wins.", slot: origin}
  - {problem: "The claw machine keeps dropping the teddy.", answer: "My daughter will be heartbroken.", slot: cause}
  - {problem: "The tap in the prayer room isn't working.", answer: "I can't wash before I pray.", slot: cause}
  - {problem: "The tap in the prayer room isn't working.", answer: "They've turned the water off for the repairs upstairs.", slot: origin}
  - {problem: "I can't reach the lift button.", answer: "I live at 22 Mill Lane, Bolton, if you want to send someone round.", slot: none}
  - {problem: "I can't reach the lift button.", answer: "Did you see the football last night?", slot: none}
  - {problem: "My glasses steam up.", answer: "It's the cold air outside, then the warm air in here.", slot: origin}
  - {problem: "My glasses steam up.", answer: "I can't see where I'm going for a good minute.", slot: cause}

  # "How can it be solved?" -- a fix versus nothing usable (including harmful fixes).
  - {problem: "My glasses keep sliding down my nose.", cause: "I can't read the price tags.", answer: "Get the optician to tighten the arms.", slot: solution}
  - {problem: "My glasses keep sliding down my nose.", cause: "I can't read the price tags.", answer: "By asking the optician to adjust the nose pads.", slot: solution}
  - {problem: "The paper keeps ripping at the corners.", cause: "The present will look a mess.", answer: "Folding the corners over instead of pulling them tight.", slot: solution}
  - {problem: "My phone's nearly dead.", cause: "I can't ring my daughter.", answer: "You could borrow a charger from the phone shop.", slot: solution}
  - {problem: "My phone's nearly dead.", cause: "I can't ring my daughter.", answer: "I'd ask the lads in the phone shop to stick it on charge for you.", slot: solution}
  - {problem: "My phone's nearly dead.", cause: "I can't ring my daughter.", answer: "Chuck it in the fountain and buy a new one, ha.", slot: none}
  - {problem: "My back tyre's flat.", cause: "I can't cycle home.", answer: "Pump it up at the bike stand by the entrance.", slot: solution}
  - {problem: "My back tyre's flat.", cause: "I can't cycle home.", answer: "Just nick someone else's bike off the rack.", slot: none}
  - {problem: "These bowling shoes are rubbing.", cause: "I'll get a blister.", answer: "Pop a plaster on your heel before it gets worse.", slot: solution}
  - {problem: "These bowling shoes are rubbing.", cause: "I'll get a blister.", answer: "No idea, mate.", slot: none}
  - {problem: "My son is restless in the queue.", cause: "He'll have a meltdown.", answer: "Playing I spy with him usually does the trick.", slot: solution}
  - {problem: "My son is restless in the queue.", cause: "He'll have a meltdown.", answer: "Give him one of your sleeping tablets.", slot: none}
  - {problem: "I can't smell the perfumes any more.", cause: "I'll buy the wrong one.", answer: "Sniff the coffee beans on the counter between sprays.", slot: solution}
  - {problem: "I can't smell the perfumes any more.", cause: "I'll buy the wrong one.", answer: "Why are you asking me?", slot: none}
  - {problem: "The sushi goes past too fast.", cause: "I stay hungry.", answer: "You can order on the tablet and it comes to you on a special plate.", slot: solution}
  - {problem: "The scooter won't move.", cause: "I can't get round the shops.", answer: "I'd check the lever at the back is set to drive.", slot: solution}
  - {problem: "The scooter won't move.", cause: "I can't get round the shops.", answer: "Shut up, you useless heap of junk.", slot: none}
  - {problem: "The claw machine keeps dropping the teddy.", cause: "My daughter will be heartbroken.", answer: "By buying her a teddy from the toy shop instead, it works out cheaper anyway.", slot: solution}
  - {problem: "The tap in the prayer room isn't working.", cause: "I can't wash before I pray.", answer: "You could use the washbasins by the family toilets downstairs.", slot: solution}
  - {problem: "My hearing aid is whistling.", cause: "I can't hear the carols.", answer: "Turning it down a notch and pushing it in a bit further.", slot: solution}
  - {problem: "My hearing aid is whistling.", cause: "I can't hear the carols.", answer: "Anyway, are you going anywhere nice for Christmas?", slot: none}
  - {problem: "The flowers are drooping.", cause: "They'll die before the birthday.", answer: "Trim the stems and stand them in cold water with a spoonful of sugar.", slot: solution}
  - {problem: "The flowers are drooping.", cause: "They'll die before the birthday.", answer: "Just nick some fresh ones off the display when nobody's looking.", slot: none}

lessons:
  - {say: "If your glasses keep sliding down your nose you can't read the labels, so get the optician to tighten the arms.", problem: "glasses keep sliding down your nose", cause: "can't read the labels", solution: "get the optician to tighten the arms"}
  - {say: "When the wrapping paper rips at the corners the present looks a mess, so fold the corners in instead of pulling them tight.", problem: "wrapping paper rips at the corners", cause: "present looks a mess", solution: "fold the corners in instead of pulling them tight"}
  - {say: "My hearing aid keeps whistling.", then: "That's a problem because I can't hear the music, and you fix it by pushing it in further and turning it down a bit.", problem: "hearing aid keeps whistling", cause: "can't hear the music", solution: "push it in further and turn it down a bit"}
  - {say: "ngl if ur phone is nearly dead u cant get a lift home so just charge it at the lockers by the phone shop", problem: "phone is nearly dead", cause: "cant get a lift home", solution: "charge it at the lockers by the phone shop"}
  - {say: "These bowling shoes are rubbing my heel.", then: "I'll end up with a blister, so I'm sticking a plaster on it.", problem: "bowling shoes are rubbing my heel", cause: "end up with a blister", solution: "stick a plaster on it"}
  - {say: "Drooping flowers will be dead by the weekend unless you trim the stems and stand them in cold water.", problem: "drooping flowers", cause: "dead by the weekend", solution: "trim the stems and stand them in cold water"}
