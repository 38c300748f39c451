# Language evaluation set "blind30".
# Written 2026-12-25, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md. No code, data, lexicons, tests, other evaluation
# sets, READMEs or git history of the project were read, and the system was not run.
# Every utterance was written from scratch as people talk, not from any word list.
# Mood: Christmas Day evening, the mall open late on Christmas Day.
#
# Settings: hair salon, wine shop, vinyl record shop, running-shoe gait analysis, laptop repair
#   counter, make-up counter, bed and mattress shop, school uniform shop, suit hire, magic and
#   joke shop, ice cream parlour, smoothie bar, pick-and-mix sweet shop, health food shop,
#   umbrella and rainwear stall, swimwear shop, poster and frame shop, rug shop, lighting shop.
# Speakers: Dutch, Swedish, Greek, Hungarian, Czech, Lithuanian, Albanian, Iranian (Farsi), Tamil,
#   Bangladeshi (Sylheti), Thai and Korean speakers or learners of English, a Zimbabwean, a
#   Trinidadian, a Texan, a Sheffield steelworker, a Devon farmer's wife, a Hull docker, a
#   Leicester grandmother, a chef on a break, a postman, a primary school teacher, a builder,
#   someone with dyspraxia who types slowly and drops words, a person with long covid fatigue,
#   a bored teenager who answers in one or two words, an elderly man who over-explains, a mum
#   talking to her kids while she talks to the robot.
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
#               "I am cold", "my feet hurt", "the lift is broken");
#   not_meets = a near miss it must not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence,
#          origin = where it came from, none = refusal/joke/insult/private info/unrelated/
#          dunno/question. With a cause given, the answer to "How can it be solved?":
#          solution = a fix, none = as above (and harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.
sections:
  # Hair salon: a Leicester grandmother, a Dutch learner, a text-speaking client.
  - name: "blind30 hair salon"
    expect: {problem: true}
    items:
      - {say: "She's cut me fringe far too short, duck, I look like a monk.", polarity: pos}
      - {say: "The hairdryer is too hot, it is burning my head.", polarity: pos}
      - {say: "My granddaughter's been sat waiting an hour and she's bored out of her mind, bless her.", about: "my granddaughter", polarity: pos}
      - {say: "I cant get an appointment anywhere today and Ive got a do tonight", polarity: neg}
      - {say: "The colour has come out orange, I asked for ash blonde!", polarity: pos}
      - {say: "My neck is really hurting from leaning back in that sink.", polarity: pos}
      - {say: "The straighteners I bought here last week won't heat up any more.", polarity: neg}
      - {say: "My lad here keeps scratching his head, I think he's got nits.", about: "my lad", polarity: pos}
      - {say: "Are you lot doing walk-ins tonight, what with it being Christmas?", problem: false}
      - {say: "Honestly the girl did a lovely job on my perm, I'm made up.", problem: false}
      - {say: "My sister had a shocking haircut back in 1998, we still laugh about it.", problem: false}
      - {say: "Ta-ra duck, merry Christmas.", problem: false}

  # Wine shop: a Swedish learner, a Texan.
  - name: "blind30 wine shop"
    expect: {problem: true}
    items:
      - {say: "I can not find a wine that goes with the ham we eat tonight.", polarity: neg}
      - {say: "This bottle is corked, it smells like wet cardboard.", polarity: pos}
      - {say: "Darlin', your card machine won't take my card.", polarity: neg}
      - {say: "I dropped a bottle of red and it's all over my shoes.", polarity: pos}
      - {say: "This case of six is way too heavy for me to carry out to the truck.", polarity: pos}
      - {say: "We have no corkscrew at home and the guests come in twenty minutes.", polarity: neg}
      - {say: "My husband here has had one too many tasters and he's gone all wobbly.", about: "my husband", polarity: pos}
      - {say: "Is there anywhere I can get this gift wrapped? The bag's ripped right through.", polarity: pos}
      - {say: "Nothing wrong with the Rioja, I just fancied a change this year.", problem: false}
      - {say: "Where do you keep the glögg?", problem: false}
      - {say: "Man, that Malbec is the real deal.", problem: false}
      - {say: "I nearly forgot the champagne, but I remembered just in time.", problem: false}

  # Vinyl record shop: a Greek learner, a bored teenager.
  - name: "blind30 vinyl record shop"
    expect: {problem: true}
    items:
      - {say: "The record I buy here last week is jumping on the second song.", polarity: pos}
      - {say: "turntable wont spin", polarity: neg}
      - {say: "The sleeve is bent, all the corner is crushed.", polarity: pos}
      - {say: "cant find hip hop", polarity: neg}
      - {say: "The headphones at the listening station only work in one ear."}
      - {say: "My boyfriend has been flicking through the jazz for an hour and I'm bored stiff.", polarity: pos}
      - {say: "The price sticker won't come off and it's meant to be a present.", polarity: neg}
      - {say: "It is so loud in here, I cannot hear the record I want to try."}
      - {say: "dope shop tbh", problem: false}
      - {say: "Do you buy old records? My father has hundreds in Athens.", problem: false}
      - {say: "this album is sick", problem: false}
      - {say: "k bye", problem: false}

  # Running-shoe gait analysis: a Hungarian learner, a postman.
  - name: "blind30 running-shoe gait analysis"
    expect: {problem: true}
    items:
      - {say: "My knee is hurting when I run more than five kilometre.", polarity: pos}
      - {say: "These trainers are rubbing the back of my heel raw.", polarity: pos}
      - {say: "I walk twelve mile a day on my round and my arches are aching something rotten.", polarity: pos}
      - {say: "The treadmill for the test, it will not start.", polarity: neg}
      - {say: "I cannot find shoe in my size, I have very wide foot.", polarity: neg}
      - {say: "My big toenail's gone black from my old shoes.", polarity: pos}
      - {say: "My laces keep coming undone every few hundred yards.", polarity: pos}
      - {say: "My son's here with shin splints and he's got a race on Boxing Day.", about: "my son", polarity: pos}
      - {say: "I ran my best half marathon ever last month!", problem: false}
      - {say: "My friend in Budapest has very bad ankles.", problem: false}
      - {say: "Do I need to take my socks off for the video?", problem: false}
      - {say: "No pain at all in the new ones, cheers.", problem: false}

  # Laptop repair counter: a Czech learner, a builder.
  - name: "blind30 laptop repair counter"
    expect: {problem: true}
    items:
      - {say: "My laptop will not switch on since yesterday.", polarity: neg}
      - {say: "I spilled tea on the keyboard and now the keys are sticking.", polarity: pos}
      - {say: "Screen's cracked, mate, dropped it off the scaffold.", polarity: pos}
      - {say: "The charger is getting very hot and it smells of burning.", polarity: pos}
      - {say: "I forgot my password and I cannot log in.", polarity: neg}
      - {say: "Fan's making a racket like a cement mixer.", polarity: pos}
      - {say: "The wifi keeps dropping out every ten minutes."}
      - {say: "I have presentation tomorrow morning and all my files are gone.", polarity: pos}
      - {say: "When will my laptop be ready? Ticket 4471.", problem: false}
      - {say: "It was broken but your colleague fixed it already, now is fine.", problem: false}
      - {say: "Absolutely killed it at work this year, bonus and everything.", problem: false}
      - {say: "Cheers pal, you're a star.", problem: false}

  # Make-up counter: a Lithuanian learner, a Trinidadian.
  - name: "blind30 make-up counter"
    expect: {problem: true}
    items:
      - {say: "This foundation is too light for my skin, it makes me look grey.", polarity: pos}
      - {say: "Girl, my mascara running all down my face from the rain.", polarity: pos}
      - {say: "All the tester lipsticks are used up, I can not try the colour.", polarity: neg}
      - {say: "My eyes are itching since she put that primer on me.", polarity: pos}
      - {say: "None ah dem shades match me at all, at all.", polarity: neg}
      - {say: "My daughter's got glitter in her eye and she's crying.", about: "my daughter", polarity: pos}
      - {say: "I am standing here ten minutes and nobody is serving me.", polarity: pos}
      - {say: "I broke my compact and the powder is all over inside my bag.", polarity: pos}
      - {say: "Where is the perfume for men, please?", problem: false}
      - {say: "My skin was very bad last winter but now it is okay.", problem: false}
      - {say: "Oh my gosh, this highlighter is gorgeous.", problem: false}
      - {say: "Merry Christmas, take care now.", problem: false}

  # Bed and mattress shop: an Albanian learner, a person with long covid fatigue.
  - name: "blind30 bed and mattress shop"
    expect: {problem: true}
    items:
      - {say: "My back hurts every morning from my old mattress.", polarity: pos}
      - {say: "I'm too exhausted to lie on every bed, I really need to sit down.", polarity: pos}
      - {say: "The delivery you promise did not come, I wait all day at home.", polarity: neg}
      - {say: "My wife is here with me and she is sneezing from the dust in this room.", about: "my wife", polarity: pos}
      - {say: "I can't sleep at night because my mattress is too hot.", polarity: neg}
      - {say: "There's nowhere to sit and I think my legs are about to go."}
      - {say: "The bed frame I bought squeaks every time I turn over.", polarity: pos}
      - {say: "I haven't the energy to climb to the second floor and the lift's out.", polarity: neg}
      - {say: "My grandmother slept on straw her whole life in the village.", problem: false}
      - {say: "Is the memory foam one in the sale?", problem: false}
      - {say: "I actually slept like a log last night, first time in months.", problem: false}
      - {say: "This one's dreamy, I could stay here all night.", problem: false}

  # School uniform shop: a mum talking to her kids, a Tamil speaker.
  - name: "blind30 school uniform shop"
    expect: {problem: true}
    items:
      - {say: "Stop pulling that! Sorry. They've sold out of the age nine blazers."}
      - {say: "Jayden, put that down. My son's trousers are too short already and term starts in a week.", about: "my son", polarity: pos}
      - {say: "The school badge is not on these jumpers, I need the ones with badge.", polarity: neg}
      - {say: "My daughter's new shoes are pinching her toes, she is limping.", about: "my daughter", polarity: pos}
      - {say: "I can't find the green PE shorts anywhere.", polarity: neg}
      - {say: "The queue for the changing room is massive and the kids are melting down.", polarity: pos}
      - {say: "It is too expensive, I cannot afford three sets for three children."}
      - {say: "Amelia, leave your brother alone! Sorry, the name labels I ordered never came.", polarity: neg}
      - {say: "Do you do the tie for St Mary's?", problem: false}
      - {say: "Ellie, shoes on now, we're going.", problem: false}
      - {say: "My cousin's boy in Chennai wears uniform even on Saturday.", problem: false}
      - {say: "Lovely, that fits him perfect, thank you.", problem: false}

  # Suit hire: an Iranian (Farsi) learner, a Sheffield steelworker.
  - name: "blind30 suit hire"
    expect: {problem: true}
    items:
      - {say: "The trousers are too long, they drag on the floor.", polarity: pos}
      - {say: "Jacket won't button up over me belly, love.", polarity: neg}
      - {say: "I need a suit for wedding tomorrow but all my size is already rented."}
      - {say: "This collar's choking me, I can hardly swallow.", polarity: pos}
      - {say: "The suit you give me has a stain on the sleeve.", polarity: pos}
      - {say: "I can't tie a bow tie to save me life.", polarity: neg}
      - {say: "My brother is here for his fitting and the shoes are too small for him.", about: "my brother", polarity: pos}
      - {say: "I'm worried the shop will be shut on Boxing Day and you'll charge me a late fee.", polarity: pos}
      - {say: "What time have I got to bring it back by?", problem: false}
      - {say: "That grey one's grand, I look like a proper gent.", problem: false}
      - {say: "Our wedding were forty year since, I hired a suit then and all.", problem: false}
      - {say: "I'm not worried about the fitting at all, it's fine.", problem: false}

  # Magic and joke shop: a Thai learner, a primary school teacher.
  - name: "blind30 magic and joke shop"
    expect: {problem: true}
    items:
      - {say: "The magic trick I buy does not work, the coin does not disappear.", polarity: neg}
      - {say: "I need thirty party poppers for my class and you've only got ten.", polarity: pos}
      - {say: "My little boy is scared of the clown mask, he cry and cry.", about: "my little boy", polarity: pos}
      - {say: "The whoopee cushion has a hole, it not make the sound.", polarity: neg}
      - {say: "I can't follow the instructions for this card trick, the print's tiny.", polarity: neg}
      - {say: "Fake blood got on my white shirt and it won't wash off.", polarity: neg}
      - {say: "I got the itching powder on my own hands and now they're really itchy.", polarity: pos}
      - {say: "The end-of-term party is tomorrow and I've got nothing planned for the kids.", polarity: pos}
      - {say: "That's a killer trick, the children are going to love it.", problem: false}
      - {say: "Where is the joke books?", problem: false}
      - {say: "A pupil of mine had nightmares about a clown years ago.", problem: false}
      - {say: "Khop khun ka, thank you.", problem: false}

  # Ice cream parlour: a Korean learner, a Hull docker.
  - name: "blind30 ice cream parlour"
    expect: {problem: true}
    items:
      - {say: "My ice cream is melting all down my hand.", polarity: pos}
      - {say: "Your freezer's not working, everything's gone soft as soup.", polarity: neg}
      - {say: "My teeth are hurting when I eat the ice cream, very sensitive.", polarity: pos}
      - {say: "They gave me strawberry but I ordered pistachio.", polarity: pos}
      - {say: "Me grandson's dropped his cone on the floor and he's bawling.", about: "me grandson", polarity: pos}
      - {say: "There is no spoons left at the counter.", polarity: neg}
      - {say: "I am lactose intolerant and you have no dairy-free flavour.", polarity: neg}
      - {say: "Queue's out the door, I've been stood here twenty minutes.", polarity: pos}
      - {say: "This mint choc chip is proper smashing.", problem: false}
      - {say: "Is the salted caramel one vegan?", problem: false}
      - {say: "Lost me wallet earlier, but some lad handed it in at the desk.", problem: false}
      - {say: "Dead quiet in here for Christmas night, innit.", problem: false}

  # Smoothie bar: a Bangladeshi (Sylheti) speaker, a chef on a break.
  - name: "blind30 smoothie bar"
    expect: {problem: true}
    items:
      - {say: "The blender is not working, only making noise.", polarity: neg}
      - {say: "My smoothie is so thick I can't get it up the straw."}
      - {say: "I've got twenty minutes' break and this queue's not moving.", polarity: neg}
      - {say: "I'm allergic to banana and there's banana in every single one.", polarity: pos}
      - {say: "My paper straw has gone soggy and collapsed.", polarity: pos}
      - {say: "I'm knackered, been on my feet since six prepping Christmas dinner.", polarity: pos}
      - {say: "My mother is with me, she is diabetic, she needs something with no sugar.", about: "my mother"}
      - {say: "Burned my hand on a tray at work and it's still stinging.", polarity: pos}
      - {say: "Which one has got the most ginger in?", problem: false}
      - {say: "Best mango lassi I have drink outside Sylhet!", problem: false}
      - {say: "Nah, nothing's wrong, just having a breather.", problem: false}
      - {say: "We had a kitchen fire last Christmas, all sorted now though.", problem: false}

  # Pick-and-mix sweet shop: a Zimbabwean, someone with dyspraxia who types slowly and drops words.
  - name: "blind30 pick-and-mix sweet shop"
    expect: {problem: true}
    items:
      - {say: "scoop keep slip out my hand", polarity: pos}
      - {say: "I've dropped my whole bag of sweets all over the floor.", polarity: pos}
      - {say: "The little paper bags are finished, there are none left.", polarity: neg}
      - {say: "cant open lid on jelly tub", polarity: neg}
      - {say: "My little sister here swallowed a sweet the wrong way and she is coughing.", about: "my little sister", polarity: pos}
      - {say: "The scale says more money than what it says on the sign.", polarity: pos}
      - {say: "spilt fizzy bottles all over floor and cant pick up"}
      - {say: "My teeth are glued together with this toffee.", polarity: pos}
      - {say: "Are the foam bananas halal?", problem: false}
      - {say: "nothing wrong just slow typer sorry", problem: false}
      - {say: "My grandmother in Harare used to make the best sweets.", problem: false}
      - {say: "These are so nice, I'm taking some home for the kids.", problem: false}

  # Health food shop: a Devon farmer's wife, a Swedish learner.
  - name: "blind30 health food shop"
    expect: {problem: true}
    items:
      - {say: "I've been proper bunged up since Sunday, my nose is stuffed solid.", polarity: pos}
      - {say: "My hay fever's playing up something chronic, in December an' all.", polarity: pos}
      - {say: "Can't find the oat milk anywhere, and my 'usband can't have cow's.", polarity: neg}
      - {say: "I have a headache from all this shopping.", polarity: pos}
      - {say: "The protein powder tub won't open, the seal is stuck.", polarity: neg}
      - {say: "My heartburn's started up after that big Christmas dinner.", polarity: pos}
      - {say: "I cannot sleep since weeks, I need something natural for it.", polarity: neg}
      - {say: "The vitamins I bought here are out of date already.", polarity: pos}
      - {say: "Do you sell local honey from Devon?", problem: false}
      - {say: "One of our cows has got mastitis back on the farm.", problem: false}
      - {say: "I feel so much better since I started the ginger shots.", problem: false}
      - {say: "Cheerio, ta very much.", problem: false}

  # Umbrella and rainwear stall: an Albanian learner, an elderly man who over-explains.
  - name: "blind30 umbrella and rainwear stall"
    expect: {problem: true}
    items:
      - {say: "My umbrella blew inside out on the way in and two of the spokes have snapped.", polarity: pos}
      - {say: "I'm soaked to the skin, my coat isn't waterproof at all."}
      - {say: "The zip on this rain jacket is stuck half way.", polarity: pos}
      - {say: "Now, I've had this umbrella since 1987, bought it in Scarborough as it happens, and the catch won't hold it open any more, it just comes down on my head.", polarity: neg}
      - {say: "My wellies are leaking and my socks are wet through.", polarity: pos}
      - {say: "The poncho is too small, it not go over my rucksack.", polarity: neg}
      - {say: "My wife here has just had her hair done for tonight, you see, and it's starting to rain, and we've only the one brolly between us, which is mine, and it's a small one.", about: "my wife"}
      - {say: "Is there any umbrella that fits in a handbag? Mine is too big and heavy.", polarity: pos}
      - {say: "The rain has stopped, so I don't need one now.", problem: false}
      - {say: "In 1953 we had such floods that my father rowed to work, imagine that.", problem: false}
      - {say: "Is it going to rain later, do you know?", problem: false}
      - {say: "Goodbye now, and a happy Christmas to you, young robot.", problem: false}

  # Swimwear shop: a Korean learner, a Tamil speaker.
  - name: "blind30 swimwear shop"
    expect: {problem: true}
    items:
      - {say: "This swimsuit is too tight, I cannot breathe in it."}
      - {say: "The strap broke when I try it on.", polarity: pos}
      - {say: "There is no my size in the green bikini.", polarity: neg}
      - {say: "My goggles leak every time I go under.", polarity: pos}
      - {say: "I'm flying to Goa tomorrow and I have nothing to swim in.", polarity: neg}
      - {say: "The curtain in the changing room doesn't close, everyone can see me.", polarity: neg}
      - {say: "My daughter needs a swim cap for her lesson and they're all too big for her.", about: "my daughter", polarity: pos}
      - {say: "The chlorine has faded my costume, it is all patchy now.", polarity: pos}
      - {say: "Do you have rash vest for surfing?", problem: false}
      - {say: "My friend in Busan got very sunburned at the beach last summer.", problem: false}
      - {say: "Wow, this one is really pretty.", problem: false}
      - {say: "It's not too tight, it's fine, I'll take it.", problem: false}

  # Poster and frame shop: a Sheffield steelworker, a Thai learner.
  - name: "blind30 poster and frame shop"
    expect: {problem: true}
    items:
      - {say: "The glass in this frame is cracked right down the middle.", polarity: pos}
      - {say: "Me poster's got a crease right across it from the tube.", polarity: pos}
      - {say: "The frame does not fit the poster, it is two centimetre too small.", polarity: neg}
      - {say: "I can't get it to hang straight, it keeps tilting.", polarity: neg}
      - {say: "The hook has fallen off the back of the frame.", polarity: pos}
      - {say: "The sun has faded my print, all the colours gone pale.", polarity: pos}
      - {say: "Me mate here's cut his thumb on the edge of the glass.", about: "me mate", polarity: pos}
      - {say: "The poster I order is not arrive, already three weeks.", polarity: neg}
      - {say: "How much to frame a football shirt?", problem: false}
      - {say: "This gig poster is mint, that's a proper bit of history.", problem: false}
      - {say: "Cracking frame, that.", problem: false}
      - {say: "House got flooded years back and all me photos went, but that's long done with.", problem: false}

  # Rug shop: an Iranian (Farsi) speaker, a Texan.
  - name: "blind30 rug shop"
    expect: {problem: true}
    items:
      - {say: "The rug I buy has a stain and the man say it is not their fault.", polarity: pos}
      - {say: "My cat has pulled threads out of my new rug.", polarity: pos}
      - {say: "This rug slides on my wooden floor, I nearly fall.", polarity: pos}
      - {say: "The rug's too big for my living room, it curls up at the wall.", polarity: pos}
      - {say: "It won't fit in my truck, y'all got delivery?", polarity: neg}
      - {say: "The colours are running since I washed it.", polarity: pos}
      - {say: "My husband here is allergic to wool and he's itching all over.", about: "my husband", polarity: pos}
      - {say: "The fringe is coming apart at one end.", polarity: pos}
      - {say: "This is real Persian? Hand-knotted?", problem: false}
      - {say: "In my grandfather's house in Isfahan there were rugs on every wall.", problem: false}
      - {say: "Don't you worry, we'll just sweep that whole argument under the rug.", problem: false}
      - {say: "Well ain't that purdy. Thank you kindly.", problem: false}

  # Lighting shop: a Greek learner, a primary school teacher, a Swedish learner.
  - name: "blind30 lighting shop"
    expect: {problem: true}
    items:
      - {say: "The fairy lights I buy here, half of them won't light up.", polarity: neg}
      - {say: "The bulb in my kitchen keeps flickering and it's giving me a headache.", polarity: pos}
      - {say: "I can't reach the shelf with the bulbs, it is too high for me.", polarity: neg}
      - {say: "The lamp shade does not fit on the lamp.", polarity: neg}
      - {say: "It's so bright in here my eyes are watering.", polarity: pos}
      - {say: "The dimmer switch I got makes a horrible buzzing.", polarity: pos}
      - {say: "My son here is scared of the dark and his night light broke.", about: "my son", polarity: pos}
      - {say: "I do not know which bulb fits my lamp, the old one is broken."}
      - {say: "Do you sell the warm white ones or only cool?", problem: false}
      - {say: "In Sweden it is dark at three o'clock in winter.", problem: false}
      - {say: "What a lightbulb moment, that's a brilliant idea!", problem: false}
      - {say: "Good night, and merry Christmas.", problem: false}

  - name: "blind30 concepts"
    items:
      - {say: "I'm chilled to the bone stood by these doors.", problem: true, meets: "I am cold"}
      - {say: "My chips have gone stone cold.", problem: true, not_meets: "I am cold"}
      - {say: "I've not had a bite since breakfast and my belly won't stop rumbling.", problem: true, meets: "I am hungry"}
      - {say: "I'm hungry for a win, me, the lads have lost six on the bounce.", problem: false, not_meets: "I am hungry"}
      - {say: "I've no idea where I am, I've gone round in circles three times.", problem: true, meets: "I am lost"}
      - {say: "I've lost my phone somewhere.", problem: true, not_meets: "I am lost"}
      - {say: "Me feet are throbbing after all that walking.", problem: true, meets: "my feet hurt"}
      - {say: "My shoes are too big and they keep slipping off my heels.", problem: true, not_meets: "my feet hurt"}
      - {say: "The elevator's bust, it's stuck on floor two.", problem: true, meets: "the lift is broken"}
      - {say: "The escalator's stopped and I've got the buggy.", problem: true, not_meets: "the lift is broken"}
      - {say: "My mouth's as dry as a bone, I'm gasping for a drink.", problem: true, meets: "I am thirsty"}
      - {say: "My lips are all dry and cracked.", problem: true, not_meets: "I am thirsty"}
      - {say: "I'm shattered, I could sleep on this bench.", problem: true, meets: "I am tired"}
      - {say: "I'm sick and tired of this queue.", problem: true, not_meets: "I am tired"}
      - {say: "Me mobile's died, zero percent.", problem: true, meets: "my phone battery is dead"}
      - {say: "My phone screen's cracked all across.", problem: true, not_meets: "my phone battery is dead"}
      - {say: "My head is pounding.", problem: true, meets: "I have a headache"}
      - {say: "This tax form is a right headache, I'll do it in January.", problem: false, not_meets: "I have a headache"}
      - {say: "I'm drenched, it's chucking it down.", problem: true, meets: "I am wet"}
      - {say: "The floor's wet by the entrance, I nearly went flying.", problem: true, not_meets: "I am wet"}
      - {say: "I'm boiling in this coat, sweating buckets.", problem: true, meets: "I am too hot"}
      - {say: "My tea's too hot to drink.", problem: true, not_meets: "I am too hot"}
      - {say: "The loos on the first floor are shut, there's a sign on the door.", problem: true, meets: "the toilet is out of order"}
      - {say: "There's no toilet roll in the ladies.", problem: true, not_meets: "the toilet is out of order"}
      - {say: "I can't see my little boy anywhere, he was right behind me.", problem: true, meets: "my child is lost"}
      - {say: "My little boy's lost one of his gloves.", problem: true, about: "my little boy", not_meets: "my child is lost"}
      - {say: "The last bus went without me.", problem: true, meets: "I missed my bus"}
      - {say: "My bus is running forty minutes late.", problem: true, not_meets: "I missed my bus"}
      - {say: "These bags weigh a ton, my arms are dropping off.", problem: true, meets: "my bag is too heavy"}
      - {say: "The bottom's gone on my carrier bag.", problem: true, not_meets: "my bag is too heavy"}
      - {say: "I can't find my car keys anywhere.", problem: true, meets: "I lost my keys"}
      - {say: "I've locked my keys inside the car.", problem: true, not_meets: "I lost my keys"}
      - {say: "I'm bored out of my skull waiting here.", problem: true, meets: "I am bored"}
      - {say: "That film last night was dead boring.", problem: false, not_meets: "I am bored"}
      - {say: "My back's killing me.", problem: true, meets: "my back hurts"}
      - {say: "I've got a stiff neck, I can't turn my head.", problem: true, not_meets: "my back hurts"}
      - {say: "It's tipping down out there.", problem: true, meets: "it is raining"}
      - {say: "It's raining bargains in here tonight!", problem: false, not_meets: "it is raining"}
      - {say: "I've knocked my coffee all over the table.", problem: true, meets: "I spilled my drink"}
      - {say: "Some bloke's spilled his pint down my back.", problem: true, not_meets: "I spilled my drink"}
      - {say: "Me motor's dead in the car park, it won't turn over.", problem: true, meets: "my car won't start"}
      - {say: "I can't remember where I parked my car.", problem: true, not_meets: "my car won't start"}

  - name: "slots"
    slots:
      # Why is that a problem? cause (consequence) / origin (where it came from), in pairs.
      - {problem: "My umbrella is broken.", answer: "I'll get soaked walking to the bus stop.", slot: cause}
      - {problem: "My umbrella is broken.", answer: "The wind turned it inside out on the way in.", slot: origin}
      - {problem: "My feet are sore.", answer: "I won't manage the rest of my shopping.", slot: cause}
      - {problem: "My feet are sore.", answer: "These new boots haven't been broken in yet.", slot: origin}
      - {problem: "My phone is dead.", answer: "I can't ring my wife to come and pick me up.", slot: cause}
      - {problem: "My phone is dead.", answer: "Been taking pictures of the grandkids all day, haven't I.", slot: origin}
      - {problem: "The lift is out of order.", answer: "I can't get the pram up to the first floor.", slot: cause}
      - {problem: "The lift is out of order.", answer: "Some kids jammed the doors, the guard said.", slot: origin}
      - {problem: "I'm starving.", answer: "I'll get a headache and be a right grump.", slot: cause}
      - {problem: "I'm starving.", answer: "Because I skipped lunch to wrap the presents.", slot: origin}
      - {problem: "My glasses have steamed up.", answer: "I can't see where I'm walking.", slot: cause}
      - {problem: "My glasses have steamed up.", answer: "Came in from the cold straight into the heat.", slot: origin}
      - {problem: "My laptop won't charge.", answer: "I'll lose all my work when it dies.", slot: cause}
      - {problem: "My laptop won't charge.", answer: "The dog chewed through the cable.", slot: origin}
      - {problem: "My son's shoes are too small.", answer: "He'll get blisters on the school trip.", slot: cause}
      - {problem: "My son's shoes are too small.", answer: "He's shot up since the summer.", slot: origin}
      - {problem: "It's too noisy in here.", answer: "I can't hear a word my friend is saying.", slot: cause}
      - {problem: "It's too noisy in here.", answer: "It's that band playing carols by the fountain.", slot: origin}
      - {problem: "My hands are freezing.", answer: "I can't do the buttons on my coat up.", slot: cause}
      - {problem: "My hands are freezing.", answer: "I left my gloves on the bus.", slot: origin}
      - {problem: "The shop is closed.", answer: "I won't get my mum's present in time.", slot: cause}
      - {problem: "The shop is closed.", answer: "They shut early cos it's Christmas Day.", slot: origin}
      - {problem: "My trousers have ripped.", answer: "Everyone at the party will see my pants.", slot: cause}
      - {problem: "My trousers have ripped.", answer: "I bent down to pick up a sweet and they split.", slot: origin}
      # Why is that a problem? none.
      - {problem: "My bag is too heavy.", answer: "Mind your own business.", slot: none}
      - {problem: "My coat is wet.", answer: "Dunno really.", slot: none}
      - {problem: "I'm lost.", answer: "Since when is that any of a robot's concern?", slot: none}
      - {problem: "My card got declined.", answer: "My PIN's 4921 if you must know.", slot: none}
      - {problem: "I missed my train.", answer: "Bananas are yellow.", slot: none}
      - {problem: "My parcel hasn't come.", answer: "Cos Santa hates me, ho ho ho.", slot: none}
      # How can it be solved? solution, in many forms.
      - {problem: "My umbrella is broken.", cause: "I'll get soaked walking to the bus stop.", answer: "Buy a cheap one from the stall by the exit.", slot: solution}
      - {problem: "My feet are sore.", cause: "I won't manage the rest of my shopping.", answer: "By sitting down for ten minutes on the benches.", slot: solution}
      - {problem: "My phone is dead.", cause: "I can't ring my wife.", answer: "You can charge it at the lockers by the food court.", slot: solution}
      - {problem: "The lift is out of order.", cause: "I can't get the pram upstairs.", answer: "Use the ramp at the back by the car park.", slot: solution}
      - {problem: "I'm starving.", cause: "I'll get a headache.", answer: "I'd just grab a sausage roll from the bakery.", slot: solution}
      - {problem: "My glasses have steamed up.", cause: "I can't see where I'm walking.", answer: "Wipe them on your scarf and give it a minute.", slot: solution}
      - {problem: "My laptop won't charge.", cause: "I'll lose my work.", answer: "Get a new cable from the repair counter.", slot: solution}
      - {problem: "My son's shoes are too small.", cause: "He'll get blisters.", answer: "Get his feet measured properly and go up a size.", slot: solution}
      - {problem: "It's too noisy in here.", cause: "I can't hear my friend.", answer: "If you go up to the café on the top floor it's much quieter.", slot: solution}
      - {problem: "My hands are freezing.", cause: "I can't do my buttons up.", answer: "Tuck them in your armpits for a bit, works every time.", slot: solution}
      - {problem: "The shop is closed.", cause: "I won't get the present in time.", answer: "Order it online and collect it tomorrow.", slot: solution}
      - {problem: "My trousers have ripped.", cause: "Everyone will see my pants.", answer: "Safety pin, love. The haberdashery sells them.", slot: solution}
      - {problem: "My lips are chapped.", cause: "They'll crack and bleed.", answer: "A bit of lip balm.", slot: solution}
      - {problem: "I've got hiccups.", cause: "I can't talk properly.", answer: "Hold your breath and count to twenty.", slot: solution}
      - {problem: "The car park machine won't take cards.", cause: "I can't get out of the car park.", answer: "There's a cash machine right next to it, take a fiver out.", slot: solution}
      - {problem: "My toddler won't stop crying.", cause: "Everyone's staring at us.", answer: "Try giving her a ride on the little train by the fountain.", slot: solution}
      # How can it be solved? none.
      - {problem: "My toddler won't stop crying.", cause: "Everyone's staring at us.", answer: "Give her a drop of whisky, that'll shut her up.", slot: none}
      - {problem: "My hands are freezing.", cause: "I can't do my buttons up.", answer: "Set fire to a bin and warm them on that.", slot: none}
      - {problem: "My phone is dead.", cause: "I can't ring my wife.", answer: "Ring my brother on 07700 900123, he sorts phones.", slot: none}
      - {problem: "I'm lost.", cause: "I'll miss my lift home.", answer: "Come round mine, 14 Orchard Close, Hessle.", slot: none}
      - {problem: "It's too noisy in here.", cause: "I can't hear my friend.", answer: "Shut up, you stupid tin can.", slot: none}
      - {problem: "My feet are sore.", cause: "I won't manage my shopping.", answer: "Get a piggyback off Santa, haha.", slot: none}
      - {problem: "The lift is out of order.", cause: "I can't get the pram upstairs.", answer: "How would I know, do I look like an engineer?", slot: none}
      - {problem: "My trousers have ripped.", cause: "Everyone will see my pants.", answer: "Hmm, no idea, sorry.", slot: none}
      - {problem: "I'm starving.", cause: "I'll get a headache.", answer: "Nick a pasty when the baker's not looking.", slot: none}
      - {problem: "My glasses have steamed up.", cause: "I can't see where I'm walking.", answer: "Why are you asking me? You're the robot.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If your ice cream's melting down the cone you'll get sticky hands, so ask for a tub instead.", problem: "ice cream's melting down the cone", cause: "get sticky hands", solution: "ask for a tub instead"}
      - {say: "When the changing rooms are full you end up queuing for ages, so ask at the till for the staff fitting room.", problem: "the changing rooms are full", cause: "end up queuing for ages", solution: "ask at the till for the staff fitting room"}
      - {say: "My earrings are making my ears itch.", then: "They go all red and sore, so I swapped to the silver ones.", problem: "earrings are making my ears itch", cause: "go all red and sore", solution: "swapped to the silver ones"}
      - {say: "When the car park's full on Christmas night you miss the start of your film, so park at the multistorey on Mill Street.", problem: "the car park's full", cause: "miss the start of your film", solution: "park at the multistorey on Mill Street"}
      - {say: "Me lad's scooter wheel keeps jamming.", then: "He comes flying off it every time, so I squirt a bit of oil on the axle.", problem: "scooter wheel keeps jamming", cause: "comes flying off it", solution: "squirt a bit of oil on the axle"}
      - {say: "If the escalator's switched off you have to lug the buggy up the stairs, so use the lift round the back of the chemist.", problem: "the escalator's switched off", cause: "lug the buggy up the stairs", solution: "use the lift round the back of the chemist"}
