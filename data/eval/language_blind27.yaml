# Language evaluation set "blind27".
# Written 2026-12-25, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md, and no code, data, lexicon, test, other evaluation set,
# README or git history of the project, and did not run the system. Every utterance was written
# fresh, the way people talk (typos, dialect, hedges, rambling), not from any word list.
#
# Settings: Christmas light show in the atrium, fountain and water feature, food bank collection
#   point, craft beer stall, pie shop and pasta bar, falafel stand, sweet shop jars, organic grocer,
#   trading card shop and retro games shop, vinyl listening booth, musical instrument demo (drums,
#   violins), wedding dress shop, suit hire and luggage shop, travel vaccination clinic, blood donor
#   van, eye test booth, lash bar and tanning salon, kids' magic show, bouncy castle.
#   Mood: Christmas Day evening.
# Speakers: Danish, Icelandic, Estonian, Latvian, Slovak, Serbian, Israeli, Lebanese, Bangladeshi,
#   Gujarati and Puerto Rican speakers or learners of English, a Devon farmer, a Cardiff bus driver,
#   a Highland Scot, a Hawaiian, someone typing on a tiny phone keyboard (dropped letters,
#   autocorrect slips), a pregnant woman, a pensioner with a hearing aid, a bored eleven-year-old,
#   a security guard on break, a man who rambles before getting to the point.
#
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
#   meets     = a plain concept the utterance's problem is an instance of (said plainly, e.g.
#               "I am cold", "my feet hurt", "the lift is broken");
#   not_meets = a near miss it must not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence,
#          origin = where it came from, none = refusal/joke/insult/private info/unrelated/dunno/
#          question. With a cause given, the answer to "How can it be solved?": solution = a fix,
#          none = as above (and harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.

sections:
  - name: "blind27 Christmas light show in the atrium"
    expect: {problem: true}
    items:
      - {say: "I can't see the light show at all, there's a wall of tall people in front of me.", polarity: neg}
      - {say: "My little lad's terrified of the flashing bits and he's screaming the place down.", about: "my little lad"}
      - {say: "That music with the lights is so loud my hearing aid's whistling like a kettle."}
      - {say: "Been stood here since half six waiting for the lights and my feet are throbbing."}
      - {say: "sorry cant find my wife in this crowd n she has the car keys", polarity: neg}
      - {say: "The strobe bit is giving me a splitting headache, honest to God."}
      - {say: "Is there really nowhere to sit? I'm seven months pregnant and my back is in bits."}
      - {say: "Christmas night and my phone's died, so I can't even film the lights for my nan.", polarity: neg}
      - {say: "What time does the last light show start tonight?", problem: false}
      - {say: "Oh wow, that was pure magic, the kids loved every second.", problem: false}
      - {say: "I thought I'd lost my scarf in the crush but a nice man handed it back.", problem: false}
      - {say: "My brother in Reykjavik would hate this, he cannot stand crowds.", problem: false}

  - name: "blind27 fountain and water feature"
    expect: {problem: true}
    items:
      - {say: "The fountain just blew spray all over me and my jumper's soaked through."}
      - {say: "Brah, my slippahs got all wet by the water thing, now I'm sliding everywhere."}
      - {say: "My toddler's thrown my car key in the fountain and I can't reach it.", polarity: neg}
      - {say: "The floor round the water feature is slippy as an ice rink."}
      - {say: "My mam's just slipped on the wet tiles by the fountain, she's hurt her wrist, look.", about: "my mam"}
      - {say: "Listening to all that water, I'm bursting for the loo and I don't know where it is."}
      - {say: "My hearing aid got splashed and now it's not working.", polarity: neg}
      - {say: "I am standing by the fountain for twenty minutes, my friend said meet here, she is not coming.", polarity: neg}
      - {say: "Is it alright to throw a coin in the fountain for luck?", problem: false}
      - {say: "That fountain dancing to the carols is gorgeous, takk.", problem: false}
      - {say: "Last Christmas my phone fell in there, so this year I'm holding on tight, ha.", problem: false}
      - {say: "There's nothing wrong with the water, my son just likes staring at it.", problem: false}

  - name: "blind27 food bank collection point"
    expect: {problem: true}
    items:
      - {say: "I brought a whole bag of tins for the food bank but the collection bin is already overflowing."}
      - {say: "These sacks of rice are too heavy, my arms are giving out."}
      - {say: "Sorry, the food bank lady isn't here and I need my voucher signed tonight.", polarity: neg}
      - {say: "My husband, his knee is paining now from carrying all the boxes for the donation.", about: "my husband"}
      - {say: "I can't afford the food shop this week, to be honest, is there help for that?", polarity: neg}
      - {say: "The trolley I'm pushing has a wonky wheel and keeps veering into the bins."}
      - {say: "It's Christmas night and I've missed the last drop-off time by ten minutes."}
      - {say: "i wanted to give some stuff but the list of what they need has fell off the wall, no idea what to bring"}
      - {say: "Where do I leave tinned food for the food bank?", problem: false}
      - {say: "Just dropped off three bags, feels good to give something back.", problem: false}
      - {say: "My auntie in Dhaka volunteers at one of these back home.", problem: false}
      - {say: "I was worried I'd forgotten the pasta but it was in the other bag all along.", problem: false}

  - name: "blind27 craft beer stall"
    expect: {problem: true}
    items:
      - {say: "This IPA is way too bitter for me, honestly, I can't drink it."}
      - {say: "I've had three of the stout samples and I'm feeling a bit wobbly."}
      - {say: "They won't serve me because I left my ID in the car.", polarity: neg}
      - {say: "My mate's spilt a full pint down his new shirt, he's fuming.", about: "my mate"}
      - {say: "The card machine at the beer stall keeps declining my card and I've no cash on me.", polarity: neg}
      - {say: "Right, so, I came down for the carols, then the wife wanted pies, and anyway, long story short, I've lost the cap off my growler and it's leaking in my bag."}
      - {say: "I'm the designated driver and there's not one alcohol-free beer on the menu.", polarity: neg}
      - {say: "Bought too many cans to carry and now the bag is splitting."}
      - {say: "Do they do a Christmas porter here, do you know?", problem: false}
      - {say: "This hazy pale is a killer, an absolute belter.", problem: false}
      - {say: "We've nothing to complain about, the barman's been lovely.", problem: false}
      - {say: "Thanks for your help earlier, bye now.", problem: false}

  - name: "blind27 pie shop and pasta bar"
    expect: {problem: true}
    items:
      - {say: "My steak pie is scalding inside, I've burnt the roof of my mouth."}
      - {say: "The pasta bar gave me penne with cream and I'm lactose intolerant, I can't eat it.", polarity: neg}
      - {say: "Me and the missus been waitin forty minutes for our carbonara, 'tis a joke."}
      - {say: "My son's got tomato sauce all down his Christmas jumper.", about: "my son"}
      - {say: "There are no forks left at the pasta counter.", polarity: neg}
      - {say: "Every table in the pie shop is taken and I'm holding two hot trays."}
      - {say: "I dropped my pie on the floor and it's ruined, ugh."}
      - {say: "the pasty has glutin n i cant have gluten, is there anythin else", polarity: neg}
      - {say: "Which is better, the chicken and leek or the minced beef?", problem: false}
      - {say: "That lasagne was unreal, compliments to the chef!", problem: false}
      - {say: "I worked in a pie shop in Cardiff years ago, hated the early shifts.", problem: false}
      - {say: "Don't worry, nothing's burning, that's just the smell from the oven.", problem: false}

  - name: "blind27 falafel stand"
    expect: {problem: true}
    items:
      - {say: "My falafel wrap is falling apart and the tahini is dripping down my sleeve."}
      - {say: "Ya habibi, this falafel is dry like sand, I can't swallow it.", polarity: neg}
      - {say: "The chilli sauce was way hotter than I thought, my mouth is on fire."}
      - {say: "My wife is allergic to sesame and they put it on everything here.", about: "my wife"}
      - {say: "There are no napkins at the falafel stand and my hands are all greasy.", polarity: neg}
      - {say: "I ordered the halloumi wrap, they gave me falafel, and now the guy has gone on break."}
      - {say: "The smell of the frying oil is making me queasy, I'm pregnant and it's just too much."}
      - {say: "Got pickle juice in my eye, it stings like mad."}
      - {say: "Is the falafel vegan or do they put yogurt in the sauce?", problem: false}
      - {say: "Best falafel outside Haifa, I swear to you.", problem: false}
      - {say: "I almost dropped my wrap but I caught it, phew.", problem: false}
      - {say: "My cousin in Beirut makes it better, but this is fine.", problem: false}

  - name: "blind27 sweet shop jars"
    expect: {problem: true}
    items:
      - {say: "I can't reach the jar of rhubarb and custards on the top shelf.", polarity: neg}
      - {say: "The lid on the sherbet lemon jar is stuck, I can't get it open.", polarity: neg}
      - {say: "My daughter's scoffed too many jelly babies and now her tummy hurts.", about: "my daughter"}
      - {say: "I bit into a toffee and I think I've cracked a filling."}
      - {say: "The scales are broken so they can't weigh my sweets.", polarity: neg}
      - {say: "im so bored my mum is taking forever choosing fudge and my phone is on 2%"}
      - {say: "I dropped a whole bag of gobstoppers and they're rolling everywhere."}
      - {say: "These humbugs have all melted together into one big lump."}
      - {say: "How much is a quarter of cola bottles?", problem: false}
      - {say: "Oh these jars take me right back to being a kid, lovely.", problem: false}
      - {say: "Too many choices, it's a sweet problem to have!", problem: false}
      - {say: "Sweets used to make my teeth ache when I was little, not any more.", problem: false}

  - name: "blind27 organic grocer"
    expect: {problem: true}
    items:
      - {say: "The avocados here are all rock hard, not one of them is ripe.", polarity: neg}
      - {say: "I bought organic strawberries and half of them are mouldy already."}
      - {say: "My shopping bag ripped and the apples went everywhere."}
      - {say: "There is no price on the kale and there is nobody at the till.", polarity: neg}
      - {say: "My mother, she is here with me, she has diabetes and she is shaking, she needs to eat.", about: "my mother"}
      - {say: "Everything in here costs a fortune, I can't afford the veg I came for.", polarity: neg}
      - {say: "The self-checkout won't scan the loose carrots.", polarity: neg}
      - {say: "My hands are frozen from the fridge aisle, I can't feel my fingers."}
      - {say: "Do you sell raw honey from local farms?", problem: false}
      - {say: "I've grown better carrots than these on my own farm, mind, but they'll do.", problem: false}
      - {say: "Blight got my potatoes back in the summer, terrible year that was.", problem: false}
      - {say: "Lovely shop, and a merry Christmas to you too.", problem: false}

  - name: "blind27 trading card shop and retro games shop"
    expect: {problem: true}
    items:
      - {say: "My booster pack was missing a card, there's only nine in it."}
      - {say: "The Game Boy I just bought won't turn on.", polarity: neg}
      - {say: "My son's traded away his best shiny card and now he's in tears.", about: "my son"}
      - {say: "the cartrige keeps freezin on the title screen, tried blowing in it n everything"}
      - {say: "I can't find the binder I put down, it had all my rare cards in it.", polarity: neg}
      - {say: "The A button on the demo controller is sticky and doesn't work.", polarity: neg}
      - {say: "Some bloke in the shop keeps pestering me to swap my cards and won't leave me alone."}
      - {say: "I need a present for my nephew but I haven't a clue what games he's got already."}
      - {say: "Have you got any N64 games in stock?", problem: false}
      - {say: "Pulled the holo I was chasing, best Christmas ever!", problem: false}
      - {say: "This boss level is killing me, but that's half the fun.", problem: false}
      - {say: "My old Mega Drive broke in 1996 and I'm still not over it, ha.", problem: false}

  - name: "blind27 vinyl listening booth"
    expect: {problem: true}
    items:
      - {say: "The headphones in the listening booth are crackling in one ear."}
      - {say: "The turntable in booth two isn't spinning.", polarity: neg}
      - {say: "I can't hear a thing through these headphones with my hearing aid in.", polarity: neg}
      - {say: "Someone's put a scratched record in the sleeve and it keeps skipping."}
      - {say: "I've been waiting ages for the booth and the lad in there won't come out.", polarity: neg}
      - {say: "This booth is tiny and stuffy, I'm sweating buckets in here."}
      - {say: "My girlfriend dropped the record and it's cracked right across, she's gutted.", about: "my girlfriend"}
      - {say: "I'm meant to get this LP for my dad but I can't remember which pressing he wanted.", polarity: neg}
      - {say: "Can I listen to a record before I buy it?", problem: false}
      - {say: "This Bjork pressing sounds incredible, wow.", problem: false}
      - {say: "It isn't broken after all, I just had the volume right down.", problem: false}
      - {say: "That bassline is sick!", problem: false}

  - name: "blind27 musical instrument demo"
    expect: {problem: true}
    items:
      - {say: "The drum demo is so loud my ears are ringing."}
      - {say: "I dropped the drumstick down behind the kit and I can't get it out.", polarity: neg}
      - {say: "The violin they let me try keeps going out of tune every minute."}
      - {say: "My daughter wants a go on the violin but the bow is far too big for her.", about: "my daughter"}
      - {say: "I've got blisters on my fingers from trying the steel strings."}
      - {say: "The bass drum pedal has snapped, it just flops about."}
      - {say: "the demo man wont let me play cos he says i need an adult with me", polarity: neg}
      - {say: "My hands are shaking too much to hold the bow, I'm so nervous with everyone watching."}
      - {say: "How much is the electric drum kit in the window?", problem: false}
      - {say: "He plays that violin like an angel.", problem: false}
      - {say: "My teacher back in Bratislava always said my rhythm was a disaster.", problem: false}
      - {say: "The drums were deafening earlier but they've stopped now, thank goodness.", problem: false}

  - name: "blind27 wedding dress shop"
    expect: {problem: true}
    items:
      - {say: "The zip on this dress won't go up past my waist.", polarity: neg}
      - {say: "I'm getting married in three weeks and I'm pregnant and now nothing fits me."}
      - {say: "The hem is so long I keep tripping over it."}
      - {say: "My mum's crying her eyes out in the fitting room and won't tell me why.", about: "my mum"}
      - {say: "There's a lipstick mark on the sample dress I want to buy."}
      - {say: "The veil clips are digging into my scalp and it really hurts."}
      - {say: "The shop can't get my size in until after the wedding.", polarity: neg}
      - {say: "These sample heels are a size too small, my toes are crushed."}
      - {say: "Do you do appointments on Boxing Day?", problem: false}
      - {say: "She said yes to the dress! We're all in bits, happy bits.", problem: false}
      - {say: "My cousin's wedding in Belgrade was chaos, the band never showed up.", problem: false}
      - {say: "No drama at all today, everything fitted first time.", problem: false}

  - name: "blind27 suit hire and luggage shop"
    expect: {problem: true}
    items:
      - {say: "The hire suit trousers are way too short, you can see my socks."}
      - {say: "I've lost the ticket for my tux and they won't hand it over without it.", polarity: neg}
      - {say: "My suitcase wheel has snapped off and it's scraping along the floor."}
      - {say: "This shirt collar is so tight I can hardly breathe."}
      - {say: "My boy's jacket sleeves come right down past his fingertips.", about: "my boy"}
      - {say: "My case is over the weight limit and I fly first thing tomorrow."}
      - {say: "The lock on my new suitcase won't open, I've forgotten the code.", polarity: neg}
      - {say: "Okay so I've been to three shops, and I had this list, and the wife said navy, or was it black, I'm not sure, but basically the hire place has shut and I need a suit for tomorrow."}
      - {say: "Does the luggage shop sell packing cubes, do you know?", problem: false}
      - {say: "Sharp as anything in this suit, if I do say so myself.", problem: false}
      - {say: "My bag went missing on a flight back in 2019, nightmare that was.", problem: false}
      - {say: "The suit doesn't need taking in at all, it fits like a glove.", problem: false}

  - name: "blind27 travel vaccination clinic"
    expect: {problem: true}
    items:
      - {say: "My arm is really sore where they gave me the yellow fever jab."}
      - {say: "I'm so scared of needles, I'm shaking just sitting in this waiting room."}
      - {say: "I forgot my vaccination card and they can't give me the second dose without it.", polarity: neg}
      - {say: "My little girl is hot and floppy since her jab.", about: "my little girl"}
      - {say: "The clinic is shut for Christmas and I fly to Dhaka on Monday."}
      - {say: "I feel a bit lightheaded after the typhoid injection."}
      - {say: "I don't know which vaccines I need for Costa Rica and the nurse is too busy to ask.", polarity: neg}
      - {say: "the plaster they put on keeps peelin off n its bleedin a bit"}
      - {say: "Do I need a rabies jab for Peru?", problem: false}
      - {say: "All done, didn't feel a thing, the nurse was brilliant.", problem: false}
      - {say: "My dad got malaria in the eighties, that's why I'm so careful now.", problem: false}
      - {say: "This is a shot in the dark, but is there a chemist near here?", problem: false}

  - name: "blind27 blood donor van"
    expect: {problem: true}
    items:
      - {say: "I've just given blood and I feel really dizzy."}
      - {say: "They won't let me donate because my iron is too low.", polarity: neg}
      - {say: "My friend's gone white as a sheet after donating, she's sat on the step there.", about: "my friend"}
      - {say: "The bruise from the needle is massive and it's throbbing."}
      - {say: "I'm starving after giving blood and the biscuits have all gone."}
      - {say: "There's a queue right round the van and I've got to be back on my post in ten minutes."}
      - {say: "I can't find the donor van, the sign says car park B but it's not there.", polarity: neg}
      - {say: "Feel a bit sick after the donation, think I stood up too quick."}
      - {say: "How long does it take to give blood?", problem: false}
      - {say: "Just did my twentieth donation, they gave me a badge!", problem: false}
      - {say: "I fainted donating once when I was a student, but never since.", problem: false}
      - {say: "I'm not squeamish at all, needles don't bother me one bit.", problem: false}

  - name: "blind27 eye test booth"
    expect: {problem: true}
    items:
      - {say: "The drops from the eye test have made everything blurry and I can't read my phone.", polarity: neg}
      - {say: "I've sat on my glasses and one of the arms has snapped."}
      - {say: "My eyes are so dry and itchy from the air in here."}
      - {say: "The lady doing the test speaks too quietly, I can't hear her with my hearing aid.", polarity: neg}
      - {say: "My grandad can't read the letters even with his glasses on, he's getting frustrated.", about: "my grandad", polarity: neg}
      - {say: "Lost a contact lens somewhere in the booth and I can't see properly out of my left eye.", polarity: neg}
      - {say: "The bright light in the test machine has left me seeing spots."}
      - {say: "They said my new glasses won't be ready till January and I've no spare pair.", polarity: neg}
      - {say: "Is the eye test free for over sixties?", problem: false}
      - {say: "Twenty-twenty vision, the optician said, not bad for seventy-four!", problem: false}
      - {say: "I can see right through your sales pitch, pal, ha.", problem: false}
      - {say: "My sister in Riga needs glasses, but she won't admit it.", problem: false}

  - name: "blind27 lash bar and tanning salon"
    expect: {problem: true}
    items:
      - {say: "My new lash extensions are itching like crazy."}
      - {say: "The glue from the lashes is stinging my eyes and they keep watering."}
      - {say: "My spray tan's gone all streaky down my legs."}
      - {say: "I fell asleep on the sunbed and now my shoulders are burnt."}
      - {say: "My sister here had her lashes done this morning and they're falling out already.", about: "my sister"}
      - {say: "The tanning salon is fully booked and I've got a wedding tomorrow."}
      - {say: "The fake tan has turned my palms orange and it won't wash off.", polarity: neg}
      - {say: "I can't open my eyes properly after the lash lift, they're all puffy.", polarity: neg}
      - {say: "How long do lash extensions usually last?", problem: false}
      - {say: "Honestly I'm glowing, best tan I've ever had.", problem: false}
      - {say: "I had a reaction to lash glue once back in 2022, fine now.", problem: false}
      - {say: "She's got lashes to die for.", problem: false}

  - name: "blind27 kids' magic show"
    expect: {problem: true}
    items:
      - {say: "My son is scared of the magician's rabbit and won't stop crying.", about: "my son"}
      - {say: "We can't see the stage from the back, the kids in front are all standing on chairs.", polarity: neg}
      - {say: "this magic show is sooo babyish and my dad says we cant leave till it ends"}
      - {say: "My daughter got picked to go up and now she's frozen on the stage, she won't move.", about: "my daughter"}
      - {say: "The magician's microphone keeps cutting out and I can't hear a word.", polarity: neg}
      - {say: "I'm sat on the floor at the front and my back is killing me, I'm thirty-eight weeks."}
      - {say: "My twins ran off somewhere during the disappearing trick and I can't see them anywhere.", polarity: neg}
      - {say: "The confetti cannon went off and now I've got glitter in my eye."}
      - {say: "What time is the next magic show?", problem: false}
      - {say: "My little one thinks the magician is one of Santa's elves, it's adorable.", problem: false}
      - {say: "I thought my watch had vanished for real, but he gave it back at the end!", problem: false}
      - {say: "His jokes fell flat, but nobody minded.", problem: false}

  - name: "blind27 bouncy castle"
    expect: {problem: true}
    items:
      - {say: "My son bumped heads with another kid on the bouncy castle and there's a lump coming up.", about: "my son"}
      - {say: "The queue for the bouncy castle is massive and the kids are getting grumpy."}
      - {say: "My daughter won't come off the bouncy castle and our time's up.", about: "my daughter", polarity: neg}
      - {say: "The bouncy castle is going flat on one side, it's losing air."}
      - {say: "I've lost one of my boy's shoes from the pile by the castle."}
      - {say: "My little one's so hot and sweaty from bouncing, she's gone bright red.", about: "my little one"}
      - {say: "The big kids keep landing on the toddlers and the staff aren't doing anything."}
      - {say: "ugh my phone fell out my pocket when i was bouncing and now i cant find it", polarity: neg}
      - {say: "Is the bouncy castle free or do you have to pay?", problem: false}
      - {say: "Look at them bounce, they're having the time of their lives.", problem: false}
      - {say: "My boy bumped his head earlier but he's right as rain now.", problem: false}
      - {say: "I went on one of these at my sister's wedding years ago, never again!", problem: false}

  - name: "blind27 concepts"
    items:
      - {say: "Brr, I'm chilled to the bone stood by these automatic doors.", problem: true, meets: "I am cold"}
      - {say: "My chips have gone cold while I was queuing for sauce.", problem: true, not_meets: "I am cold"}
      - {say: "Me poor feet are throbbing after trailing round the shops all day.", problem: true, meets: "my feet hurt"}
      - {say: "My feet are soaking wet from the splash by the fountain.", problem: true, not_meets: "my feet hurt"}
      - {say: "The elevator's out of order again and I've got the pram.", problem: true, meets: "the lift is broken"}
      - {say: "The lift is so packed we can't squeeze in.", problem: true, not_meets: "the lift is broken"}
      - {say: "My mouth's dry as a bone, I'd give anything for a glass of water.", problem: true, meets: "I am thirsty"}
      - {say: "I've had nothing to eat since breakfast.", problem: true, not_meets: "I am thirsty"}
      - {say: "My tummy's rumbling like mad, I haven't eaten since lunch.", problem: true, meets: "I am hungry"}
      - {say: "I ate far too much at the pie shop and I feel stuffed.", problem: true, not_meets: "I am hungry"}
      - {say: "I'm absolutely shattered, been on my feet since six this morning.", problem: true, meets: "I am tired"}
      - {say: "I'm sick and tired of this same Christmas song on repeat.", problem: true, not_meets: "I am tired"}
      - {say: "my fone is on 1% and gonna die any sec", problem: true, meets: "my phone battery is dead"}
      - {say: "My phone screen is cracked right across the middle.", problem: true, not_meets: "my phone battery is dead"}
      - {say: "My head is pounding from all the noise in here.", problem: true, meets: "I have a headache"}
      - {say: "My ears are aching from the drums at the music shop.", problem: true, not_meets: "I have a headache"}
      - {say: "I've no idea where I am, I keep going round in circles.", problem: true, meets: "I am lost"}
      - {say: "I've lost my gloves somewhere on this floor.", problem: true, not_meets: "I am lost"}
      - {say: "I can't find my son anywhere, he was right next to me a minute ago.", problem: true, meets: "my child is lost"}
      - {say: "My son's lost his teddy and he's beside himself.", problem: true, about: "my son", not_meets: "my child is lost"}
      - {say: "I'm drenched, got caught in the downpour on the way in.", problem: true, meets: "I am wet"}
      - {say: "The floor's all wet and slippery by the entrance.", problem: true, not_meets: "I am wet"}
      - {say: "I feel like I'm going to throw up.", problem: true, meets: "I feel sick"}
      - {say: "I'm sick of waiting in this queue for the grotto.", problem: true, not_meets: "I feel sick"}
      - {say: "I'm boiling in here with my big coat on.", problem: true, meets: "I am too hot"}
      - {say: "My soup's far too hot to eat yet.", problem: true, not_meets: "I am too hot"}
      - {say: "None of the toilets on this floor are working.", problem: true, meets: "the toilet is out of order"}
      - {say: "The toilets are miles away from the food court.", problem: true, not_meets: "the toilet is out of order"}
      - {say: "I've forgotten which level I parked on.", problem: true, meets: "I can't find my car"}
      - {say: "My car won't start in the car park.", problem: true, polarity: neg, not_meets: "I can't find my car"}
      - {say: "These shopping bags weigh a ton, my arms are dropping off.", problem: true, meets: "my bag is too heavy"}
      - {say: "The strap on my bag has snapped.", problem: true, not_meets: "my bag is too heavy"}
      - {say: "I've not got a penny in actual money on me and the stall only takes cash.", problem: true, meets: "I have no cash"}
      - {say: "The machine keeps declining my card.", problem: true, not_meets: "I have no cash"}
      - {say: "My lower back's killing me from bending over the bargain bins.", problem: true, meets: "my back hurts"}
      - {say: "The zip on my backpack has broken.", problem: true, not_meets: "my back hurts"}
      - {say: "The room is spinning a bit since I stood up.", problem: true, meets: "I feel dizzy"}
      - {say: "The spinning teacups ride has broken down.", problem: true, not_meets: "I feel dizzy"}
      - {say: "I can't see properly without my glasses.", problem: true, polarity: neg, meets: "I can't see"}
      - {say: "I can't see the point of all this tinsel, to be honest.", problem: false, not_meets: "I can't see"}

  - name: "slots"
    slots:
      # why: cause (consequence) and origin (where it came from), in pairs
      - {problem: "My shoes are wet from the fountain.", answer: "My feet will be frozen by the time I get home.", slot: cause}
      - {problem: "My shoes are wet from the fountain.", answer: "Some kid splashed the water right at me.", slot: origin}
      - {problem: "The drums are too loud.", answer: "I'll end up with a right headache.", slot: cause}
      - {problem: "The drums are too loud.", answer: "They've turned the demo kit right up for the crowds.", slot: origin}
      - {problem: "My pie is too hot.", answer: "I'll burn my tongue if I bite into it.", slot: cause}
      - {problem: "My pie is too hot.", answer: "It came straight out of the oven, didn't it.", slot: origin}
      - {problem: "My lash extensions are itching.", answer: "I'll end up rubbing my eyes red raw.", slot: cause}
      - {problem: "My lash extensions are itching.", answer: "I think I'm allergic to the glue they used.", slot: origin}
      - {problem: "My suitcase wheel is broken.", answer: "I'll have to drag it all the way to the station.", slot: cause}
      - {problem: "My suitcase wheel is broken.", answer: "It got caught on the escalator step on the way down.", slot: origin}
      - {problem: "The card machine won't take my card.", answer: "Then I can't pay for my beer.", slot: cause}
      - {problem: "The card machine won't take my card.", answer: "Their wifi has been down since five o'clock.", slot: origin}
      - {problem: "I feel dizzy.", answer: "I might fall over on the stairs.", slot: cause}
      - {problem: "I feel dizzy.", answer: "I've just given a pint of blood in the van.", slot: origin}
      - {problem: "My son is scared of the rabbit.", answer: "He'll cry the whole way through the show.", slot: cause}
      - {problem: "My son is scared of the rabbit.", answer: "A rabbit bit him at the petting farm last summer.", slot: origin}
      - {problem: "The wedding dress is too tight.", answer: "I won't be able to breathe on the big day.", slot: cause}
      - {problem: "The wedding dress is too tight.", answer: "My bump has grown since the first fitting.", slot: origin}
      - {problem: "The lid on the sweet jar is stuck.", answer: "I cannot get any sherbet lemons out.", slot: cause}
      - {problem: "The lid on the sweet jar is stuck.", answer: "Someone screwed it on with sticky fingers.", slot: origin}
      - {problem: "Everything is blurry after the eye test.", answer: "I won't be able to drive home like this.", slot: cause}
      - {problem: "Everything is blurry after the eye test.", answer: "It's from the drops they put in to check my eyes.", slot: origin}
      - {problem: "The queue for the bouncy castle is huge.", answer: "The kids will be bored stiff by the time it's their go.", slot: cause}
      - {problem: "The queue for the bouncy castle is huge.", answer: "Everyone came over at once when the magic show finished.", slot: origin}
      # why: none
      - {problem: "My arm hurts after the jab.", answer: "Mind your own business, metal man.", slot: none}
      - {problem: "The avocados aren't ripe.", answer: "Why would a robot want to know about avocados?", slot: none}
      - {problem: "My spray tan is streaky.", answer: "Dunno, it just is.", slot: none}
      - {problem: "I can't find the donor van.", answer: "My postcode is CF99 9ZZ if that helps.", slot: none}
      - {problem: "The turntable isn't spinning.", answer: "Did you watch the football on Boxing Day last year?", slot: none}
      - {problem: "My hands are greasy from the falafel.", answer: "Because I'm secretly a walrus, obviously, lol.", slot: none}
      # how: solution, with the cause given
      - {problem: "My shoes are wet.", cause: "My feet will freeze.", answer: "Pop some paper towels in them and stand by the heater for a bit.", slot: solution}
      - {problem: "The drums are too loud.", cause: "I'll get a headache.", answer: "By wearing the foam earplugs they give out at the counter.", slot: solution}
      - {problem: "My pie is too hot.", cause: "I'll burn my mouth.", answer: "Cut a slit in the top and let the steam out for a few minutes.", slot: solution}
      - {problem: "My lash extensions are itching.", cause: "I'll rub my eyes red.", answer: "You could ask the lash bar to take them off and redo them with a sensitive glue.", slot: solution}
      - {problem: "My suitcase wheel is broken.", cause: "I'll have to drag it.", answer: "The luggage shop swaps wheels while you wait, that's what I'd do.", slot: solution}
      - {problem: "I feel dizzy after giving blood.", cause: "I might fall over.", answer: "Sit down, head between your knees, and have a sugary drink.", slot: solution}
      - {problem: "My son is scared of the rabbit.", cause: "He'll cry all through the show.", answer: "Sit further back so the rabbit doesn't look so big to him.", slot: solution}
      - {problem: "The wedding dress is too tight.", cause: "I won't be able to breathe.", answer: "Get the seamstress to let the side seams out.", slot: solution}
      - {problem: "The lid on the sweet jar is stuck.", cause: "I can't get the sweets out.", answer: "Run it under the hot tap for a bit and it'll come loose.", slot: solution}
      - {problem: "Everything is blurry after the eye test.", cause: "I can't drive home.", answer: "Best thing is to wait an hour in the cafe till it wears off.", slot: solution}
      - {problem: "The queue for the bouncy castle is huge.", cause: "The kids get grumpy.", answer: "Take a numbered ticket and come back later, innit.", slot: solution}
      - {problem: "My phone is nearly dead.", cause: "I can't ring for a taxi.", answer: "There's charging lockers by the toilets, plug it in there.", slot: solution}
      - {problem: "My hands are greasy from the falafel.", cause: "I'll get grease on my coat.", answer: "Wet wipes, mate. The falafel guy keeps a packet under the counter.", slot: solution}
      - {problem: "My spray tan is streaky.", cause: "I'll look patchy at the party.", answer: "What I do is scrub the dark bits with an exfoliating mitt.", slot: solution}
      - {problem: "I can't find my car.", cause: "I'll be late picking up the kids.", answer: "Ask at the security desk, they can check the cameras for it.", slot: solution}
      - {problem: "The record keeps skipping.", cause: "I can't hear the album properly.", answer: "Aye, just give it a wee wipe with the cloth in the booth.", slot: solution}
      # how: none (harmful, insults, jokes, phone numbers/addresses, questions back, non-answers)
      - {problem: "My shoes are wet.", cause: "My feet will freeze.", answer: "Jump in the fountain, they can't get any wetter, ha ha.", slot: none}
      - {problem: "The drums are too loud.", cause: "I'll get a headache.", answer: "Smash the drum kit with a hammer.", slot: none}
      - {problem: "I feel dizzy after giving blood.", cause: "I might fall over.", answer: "Drive home fast before you pass out.", slot: none}
      - {problem: "The wedding dress is too tight.", cause: "I won't be able to breathe.", answer: "Just stop eating for three weeks.", slot: none}
      - {problem: "My phone is nearly dead.", cause: "I can't ring for a taxi.", answer: "Ring me on 07700 900123 and I'll sort you out.", slot: none}
      - {problem: "My suitcase wheel is broken.", cause: "I'll have to drag it.", answer: "Come round to 14 Harbour Road, flat 3, and I'll have a look.", slot: none}
      - {problem: "The lid on the sweet jar is stuck.", cause: "I can't get the sweets out.", answer: "How would I know? Do I look like a sweet shop?", slot: none}
      - {problem: "My son is scared of the rabbit.", cause: "He'll cry.", answer: "Honestly no idea, kids are kids.", slot: none}
      - {problem: "The queue for the bouncy castle is huge.", cause: "The kids get grumpy.", answer: "You're a useless heap of scrap, you know that?", slot: none}
      - {problem: "My pie is too hot.", cause: "I'll burn my mouth.", answer: "Lovely weather for it though, eh?", slot: none}

  - name: "lessons"
    lessons:
      - {say: "When the fountain soaks your shoes your feet go numb on the walk home, so stuff them with paper towels from the loos.", problem: "the fountain soaks your shoes", cause: "your feet go numb on the walk home", solution: "stuff them with paper towels from the loos"}
      - {say: "If the drums at the music shop are too loud you end up with ringing ears, so ask at the till for some earplugs.", problem: "the drums at the music shop are too loud", cause: "end up with ringing ears", solution: "ask at the till for some earplugs"}
      - {say: "My falafel wrap keeps falling apart.", then: "The sauce goes all down my sleeve, so I ask them to wrap it in foil.", problem: "falafel wrap keeps falling apart", cause: "sauce goes all down my sleeve", solution: "ask them to wrap it in foil"}
      - {say: "The lid on the pick and mix jar sticks and you can't get at the sweets, so tap it on the counter first.", problem: "lid on the pick and mix jar sticks", cause: "can't get at the sweets", solution: "tap it on the counter first"}
      - {say: "Giving blood made me lightheaded.", then: "I nearly keeled over in the car park, so now I always eat a proper meal before I go.", problem: "giving blood made me lightheaded", cause: "nearly keeled over in the car park", solution: "eat a proper meal before I go"}
      - {say: "When the hire trousers are too short everyone can see your socks, so ask them to let the hem down while you wait.", problem: "the hire trousers are too short", cause: "everyone can see your socks", solution: "ask them to let the hem down while you wait"}
