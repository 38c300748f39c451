# Language evaluation set "blind25".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicons, tests, other evaluation
# sets, READMEs or git history of the project were read, and the system was not run.
# Every utterance was written by hand as people talk, not from any word list.
#
# Settings: pony rides in the car park, stocking-filler market, oyster and seafood bar, taco truck,
#   ramen counter, dumpling stall, smoothie bar, ice-cream parlour, popcorn and candy floss cart,
#   denture repair clinic, pushchair and car-seat shop, segway tour, drone and hoverboard shop,
#   3D printing kiosk, laptop and headphone store, sofa and rug showroom, clock repairer,
#   china and cutlery department, vacuum cleaner demo, scarf stall, chemist counter, vet's pop-up,
#   bird of prey display (the last four mostly in the concepts, slots and lessons sections).
# Speakers: Swedish, Finnish, Czech, Croatian, Lithuanian, Iranian, Nepali, Tamil, Sri Lankan,
#   Colombian, Argentinian and Moroccan learners or speakers of English, a Bostonian, a Cajun from
#   Louisiana, an Appalachian grandmother, a Kurdish taxi driver waiting for a fare, a new dad on no
#   sleep, a woman with arthritis, a twelve-year-old gamer, a man who answers in very short fragments.
# Mood: Christmas Eve shopping. Mixed in: typos, missing apostrophes, text speak, hedges, rambling,
#   politeness, sarcasm, companions' troubles, two troubles in one sentence.
#
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with them,
#                    here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#                    already over or averted, trouble of someone absent or long ago, figurative
#                    trouble words, negated trouble ("nothing wrong"), facts nobody is troubled by,
#                    thanks and goodbyes.
#   about: whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working),
#             pos otherwise; only where clear.
#   meets = a plain concept the utterance's problem is an instance of (said plainly, e.g.
#           "I am cold", "my feet hurt", "the lift is broken"); not_meets = a near miss it must
#           not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence,
#          origin = where it came from, none = refusal/joke/insult/private info/unrelated/dunno/
#          question. With a cause given, the answer to "How can it be solved?": solution = a fix,
#          none = as above (and harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.

sections:
  # ---------------------------------------------------------------- Appalachian grandmother, Argentinian dad
  - name: "blind25 pony rides in the car park"
    expect: {problem: true}
    items:
      - {say: "Lord have mercy, my grandbaby's been squallin' ever since that pony sneezed on her.", about: "my grandbaby", polarity: pos}
      - {say: "The pony wont walk, it just stands there chewin on the hay.", polarity: neg}
      - {say: "I've got horse muck all over my good Christmas shoes.", polarity: pos}
      - {say: "My boy can't reach the stirrups, his little feet are just danglin'.", about: "my boy", polarity: neg}
      - {say: "Che, the line for the ponies is enormous and my kids are getting so restless."}
      - {say: "I'm allergic to horses and my eyes are streaming like mad.", polarity: pos}
      - {say: "My little one's riding hat doesn't fit, it keeps sliding over her eyes.", about: "my little one", polarity: neg}
      - {say: "I think I dropped my parking ticket somewhere between the ponies and the pay machine."}
      - {say: "How much is a ride on the little grey one?", problem: false}
      - {say: "Oh she loved it, she's grinnin' from ear to ear!", problem: false}
      - {say: "My granddaddy broke his arm fallin' off a mule back in fifty-eight.", problem: false}
      - {say: "Nearly dropped my purse in the straw, but I caught it just in time.", problem: false}

  # ---------------------------------------------------------------- Swedish shopper, new dad on no sleep
  - name: "blind25 stocking-filler market"
    expect: {problem: true}
    items:
      - {say: "I have forgot my wallet at home and I still need three things for the stockings."}
      - {say: "The card machine on this stall isn't working, it just keeps saying declined.", polarity: neg}
      - {say: "I'm so tired I cant even remember what I came in here to buy.", polarity: neg}
      - {say: "my bag handle just snapped and the satsumas are rolling everywhere", polarity: pos}
      - {say: "The baby won't settle and everybody's looking at us.", about: "the baby"}
      - {say: "It is very crowded, I cannot get to the front of the stall at all.", polarity: neg}
      - {say: "It's Christmas Eve and I've spent all my money and still got nothing for my brother."}
      - {say: "These wool socks are all too small for my husband's big feet.", polarity: pos}
      - {say: "Where can I find the little chocolate coins?", problem: false}
      - {say: "Thank you so much, that was very helpful.", problem: false}
      - {say: "My sister had her purse stolen at this market last year.", problem: false}
      - {say: "God jul! Merry Christmas to you, little robot.", problem: false}

  # ---------------------------------------------------------------- Bostonian
  - name: "blind25 oyster and seafood bar"
    expect: {problem: true}
    items:
      - {say: "I think that oystah was off, my stomach's wicked upset.", polarity: pos}
      - {say: "I can't get this shell open, the knife keeps slippin'.", polarity: neg}
      - {say: "My wife's allergic to shellfish and she just ate a shrimp by mistake, her lips are swellin' up.", about: "my wife", polarity: pos}
      - {say: "I sliced my thumb on a shell and it's bleedin' pretty good."}
      - {say: "There's no lemon left on the counter and I ain't eatin' these plain.", polarity: neg}
      - {say: "These bar stools are way too high, my mother can't get up on one.", about: "my mother", polarity: neg}
      - {say: "Now I stink of fish and I got a party to go to tonight."}
      - {say: "We been waitin' forty minutes for two bowls of chowdah, c'mon."}
      - {say: "Is the lobster roll any good here?", problem: false}
      - {say: "That chowdah was wicked good, best I've had outside Boston.", problem: false}
      - {say: "I'm drownin' in work emails this week, it's crazy.", problem: false}
      - {say: "Nothin' wrong with the mussels, they're just fine.", problem: false}

  # ---------------------------------------------------------------- Colombian and Moroccan speakers
  - name: "blind25 taco truck"
    expect: {problem: true}
    items:
      - {say: "Ay, the salsa is too spicy, my mouth is burning!", polarity: pos}
      - {say: "My taco fell apart and now the filling is all over my shirt.", polarity: pos}
      - {say: "The truck doesn't take cards and I have no cash with me.", polarity: neg}
      - {say: "My son is celiac and there is nothing here that he can eat.", about: "my son"}
      - {say: "I am waiting so long, I think they forget my order."}
      - {say: "There is nowhere to sit and my legs are very tired."}
      - {say: "Is so cold standing outside by the truck, my fingers are numb.", polarity: pos}
      - {say: "The wind took all my napkins and my hands are covered in sauce."}
      - {say: "What is inside the al pastor?", problem: false}
      - {say: "Mmm, delicioso, these are the best tacos in the city!", problem: false}
      - {say: "I had food poisoning in Cartagena once, but that was years ago.", problem: false}
      - {say: "The truck is parked next to the north entrance.", problem: false}

  # ---------------------------------------------------------------- Nepali speaker, man in short fragments
  - name: "blind25 ramen counter"
    expect: {problem: true}
    items:
      - {say: "Too hot. Burnt my tongue.", polarity: pos}
      - {say: "Chopsticks. Can't use them.", polarity: neg}
      - {say: "My glasses are steaming from the soup, I cannot see anything."}
      - {say: "The noodles are very salty for me, I keep drinking and drinking water.", polarity: pos}
      - {say: "Spilled. Broth. All down my lap.", polarity: pos}
      - {say: "The counter is full and my father needs to sit, he is eighty-two.", about: "my father"}
      - {say: "No spoon. Soup everywhere."}
      - {say: "I ordered vegetarian but there is pork in it, and I do not eat meat."}
      - {say: "Ramen. Good. Thanks.", problem: false}
      - {say: "How long is the wait for the tonkotsu, please?", problem: false}
      - {say: "I'm dying to try the spicy miso one.", problem: false}
      - {say: "Almost knocked my bowl over but no harm done.", problem: false}

  # ---------------------------------------------------------------- Tamil speaker, Kurdish taxi driver
  - name: "blind25 dumpling stall"
    expect: {problem: true}
    items:
      - {say: "The dumplings are stuck to the paper, they tear when I pull them.", polarity: pos}
      - {say: "My fare is late and I am parked on the yellow line, the warden is coming already."}
      - {say: "I burned my mouth on the soup dumpling, the juice inside is boiling.", polarity: pos}
      - {say: "My daughter dropped her dumplings on the floor and now she is crying.", about: "my daughter", polarity: pos}
      - {say: "The chilli oil jar is empty, there is none left.", polarity: neg}
      - {say: "I cannot find my taxi keys, I had them one minute ago.", polarity: neg}
      - {say: "These ones are pork? I am Muslim, I cannot eat this, brother."}
      - {say: "My hands are all greasy and there's no napkins anywhere."}
      - {say: "Steamed or fried, which one is better?", problem: false}
      - {say: "My uncle had a dumpling shop in Chennai, long time ago it closed.", problem: false}
      - {say: "Very tasty, thank you, brother.", problem: false}
      - {say: "The dumplings come in boxes of six.", problem: false}

  # ---------------------------------------------------------------- Czech speaker, twelve-year-old gamer
  - name: "blind25 smoothie bar"
    expect: {problem: true}
    items:
      - {say: "my smoothie is soooo thick i cant even suck it up the straw lol", polarity: neg}
      - {say: "The paper straw has gone soft and it is collapsing.", polarity: pos}
      - {say: "omg brain freeze so bad rn", polarity: pos}
      - {say: "I am allergic on strawberries and they have put strawberries in my drink.", polarity: pos}
      - {say: "My phone's on 2 percent and I need it to find my mum."}
      - {say: "The blender is so loud, I cannot hear my friend on the phone.", polarity: neg}
      - {say: "bro the lid isnt on right and its leaking all over my hoodie"}
      - {say: "my little brother just spilled mango smoothie all over my switch", polarity: pos}
      - {say: "what smoothie has the most protein", problem: false}
      - {say: "just got the new zelda for christmas lets gooo", problem: false}
      - {say: "my team got totally destroyed online last night, so cringe", problem: false}
      - {say: "Děkuji, goodbye!", problem: false}

  # ---------------------------------------------------------------- Finnish and Lithuanian speakers
  - name: "blind25 ice-cream parlour"
    expect: {problem: true}
    items:
      - {say: "My ice cream is melting down my arm faster than I can eat it.", polarity: pos}
      - {say: "The cone broke in my hand.", polarity: pos}
      - {say: "My son dropped his scoop on the floor and he is so sad now.", about: "my son", polarity: pos}
      - {say: "I am lactose intolerant and there is no dairy-free flavour.", polarity: neg}
      - {say: "It is so cold in here, I should not have ordered ice cream."}
      - {say: "My teeth are very sensitive, the cold is hurting them.", polarity: pos}
      - {say: "The freezer door is broken and all the tubs are going soft."}
      - {say: "My daughter has got sprinkles stuck in her braces.", about: "my daughter", polarity: pos}
      - {say: "Which flavour is your favourite, robot?", problem: false}
      - {say: "The pistachio one is green.", problem: false}
      - {say: "When I was a kid I was sick after eating too much ice cream at a wedding.", problem: false}
      - {say: "Kiitos, it is really delicious!", problem: false}

  # ---------------------------------------------------------------- Cajun from Louisiana
  - name: "blind25 popcorn and candy floss cart"
    expect: {problem: true}
    items:
      - {say: "Mais, dat candy floss done got stuck all in my beard, cher.", polarity: pos}
      - {say: "My hands all sticky and I can't find nowhere to wash 'em."}
      - {say: "Got a popcorn hull stuck in my tooth an' it's drivin' me crazy.", polarity: pos}
      - {say: "Dat popcorn machine ain't poppin' no more, it's just smokin'.", polarity: neg}
      - {say: "My grandson ate too much sugar an' now he won't sit still for nothin'.", about: "my grandson"}
      - {say: "The bag tore open and half my popcorn's on the floor.", polarity: pos}
      - {say: "They put way too much salt on dis, I'm thirsty as all get out.", polarity: pos}
      - {say: "The fan by the door keeps blowin' the floss right off the stick."}
      - {say: "How much for a big bag of the caramel corn?", problem: false}
      - {say: "Laissez les bons temps rouler, cher! Joyeux Noël!", problem: false}
      - {say: "My cousin Thibodeaux got lost in the swamp once, years back.", problem: false}
      - {say: "Naw, I ain't stuck, I'm just lookin' around.", problem: false}

  # ---------------------------------------------------------------- woman with arthritis, Iranian speaker
  - name: "blind25 denture repair clinic"
    expect: {problem: true}
    items:
      - {say: "My dentures have cracked right down the middle and I've got family coming for dinner tonight.", polarity: pos}
      - {say: "My fingers are too stiff to get the lid off this denture pot."}
      - {say: "My husband's top plate keeps falling out when he talks.", about: "my husband", polarity: pos}
      - {say: "The clinic is closed until Monday and I cannot eat without my teeth."}
      - {say: "My gums are very sore from the new denture.", polarity: pos}
      - {say: "I can't hold the pen to fill in this form, my hands are bad today.", polarity: neg}
      - {say: "These waiting room chairs are so low, I can't get back up out of them."}
      - {say: "I've run out of denture glue and the chemist is sold out too."}
      - {say: "What time does the clinic open after Christmas?", problem: false}
      - {say: "They mended my plate in twenty minutes, wonderful service.", problem: false}
      - {say: "My late mother's dentures used to whistle when she said her s's.", problem: false}
      - {say: "There's nothing wrong with my teeth, dear, I'm collecting my neighbour's.", problem: false}

  # ---------------------------------------------------------------- new dad on no sleep, Sri Lankan speaker
  - name: "blind25 pushchair and car-seat shop"
    expect: {problem: true}
    items:
      - {say: "I can't work out how to fold this pushchair, I've been at it ten minutes.", polarity: neg}
      - {say: "The car seat doesnt fit my car, the isofix thing wont click in.", polarity: neg}
      - {say: "The baby's nappy has leaked right through her outfit.", about: "the baby", polarity: pos}
      - {say: "I've had about two hours sleep and I can barely keep my eyes open."}
      - {say: "My wife needs to feed the baby and there is no quiet place to sit.", about: "my wife"}
      - {say: "A wheel came off the pushchair I bought here last week.", polarity: pos}
      - {say: "The baby won't take her bottle, she just keeps spitting it out.", about: "the baby", polarity: neg}
      - {say: "These straps are too tight and I can't loosen them, sorry, how does this work?"}
      - {say: "Does this one come in grey?", problem: false}
      - {say: "My friend's pram got a flat tyre on holiday in Kandy.", problem: false}
      - {say: "She slept the whole way here, it's a Christmas miracle!", problem: false}
      - {say: "That's great, cheers mate, bye.", problem: false}

  # ---------------------------------------------------------------- twelve-year-old gamer, Croatian speaker
  - name: "blind25 drone and hoverboard shop"
    expect: {problem: true}
    items:
      - {say: "my drone wont connect to my phone its so annoying", polarity: neg}
      - {say: "The hoverboard keeps beeping and it will not balance."}
      - {say: "my drone got stuck up on the glass roof in the atrium", polarity: pos}
      - {say: "I fell off the demo hoverboard and my knee is bleeding.", polarity: pos}
      - {say: "the battery is already flat and i only charged it this morning"}
      - {say: "My son is crying because the drone he wanted is sold out.", about: "my son"}
      - {say: "The controller menu is all in Chinese, I cannot read the settings.", polarity: neg}
      - {say: "A propeller snapped off on my drone's very first flight.", polarity: pos}
      - {say: "Are you allowed to fly a drone inside the mall?", problem: false}
      - {say: "i totally crashed and burned in fortnite earlier lol", problem: false}
      - {say: "My brother's hoverboard caught fire back in 2016.", problem: false}
      - {say: "Hvala, you have been very kind.", problem: false}

  # ---------------------------------------------------------------- Lithuanian speaker, man in short fragments
  - name: "blind25 3D printing kiosk"
    expect: {problem: true}
    items:
      - {say: "Print failed. Spaghetti everywhere.", polarity: neg}
      - {say: "My file will not upload from the USB stick.", polarity: neg}
      - {say: "The model came out much smaller than I wanted, it is tiny.", polarity: pos}
      - {say: "Nozzle's jammed. Again."}
      - {say: "I need this gift printed before the shop closes but there are six people before me."}
      - {say: "The figure's arm snapped off when I took it off the plate.", polarity: pos}
      - {say: "My daughter touched the print bed and burned her finger.", about: "my daughter", polarity: pos}
      - {say: "Wrong colour. Wanted red."}
      - {say: "How long does a small print take?", problem: false}
      - {say: "Printed fine. Looks great.", problem: false}
      - {say: "Nothing broken. Just browsing.", problem: false}
      - {say: "The kiosk prints with PLA plastic.", problem: false}

  # ---------------------------------------------------------------- Iranian, Tamil and Bostonian speakers
  - name: "blind25 laptop and headphone store"
    expect: {problem: true}
    items:
      - {say: "My laptop will not turn on and my presentation is on it.", polarity: neg}
      - {say: "Only the left side of my headphones is working.", polarity: neg}
      - {say: "The screen is cracked, my son sat on it in the car.", polarity: pos}
      - {say: "These headphones squeeze my head, I get a headache after ten minutes.", polarity: pos}
      - {say: "My laptop gets very hot on my legs.", polarity: pos}
      - {say: "I forgot my charger and the battery is at five percent."}
      - {say: "The wifi in here keeps droppin' and I gotta send an email by noon."}
      - {say: "My grandmother can't hear anything with these earbuds.", about: "my grandmother", polarity: neg}
      - {say: "Are these ones noise cancelling?", problem: false}
      - {say: "My laptop died last week but they fixed it for free.", problem: false}
      - {say: "No trouble at all, I'm only looking for a present.", problem: false}
      - {say: "This store has the best prices in the mall, honestly.", problem: false}

  # ---------------------------------------------------------------- Moroccan and Argentinian speakers
  - name: "blind25 sofa and rug showroom"
    expect: {problem: true}
    items:
      - {say: "I sat in this sofa and now I cannot get up, it is too soft.", polarity: neg}
      - {say: "The rug will not fit in my car, it is too long.", polarity: neg}
      - {say: "My back is aching from walking around all these showrooms.", polarity: pos}
      - {say: "My toddler spilled her juice on the display rug, I'm so embarrassed.", polarity: pos}
      - {say: "I cannot find anybody to help me, all the staff are busy.", polarity: neg}
      - {say: "The sofa I ordered in October still has not arrived and my family comes tomorrow.", polarity: neg}
      - {say: "My mother feels dizzy, she needs to lie down somewhere.", about: "my mother", polarity: pos}
      - {say: "This rug sheds like crazy, my black trousers are covered in fluff.", polarity: pos}
      - {say: "Do you have this one in a darker blue?", problem: false}
      - {say: "We bought our sofa here twenty years ago and it is still perfect.", problem: false}
      - {say: "Shukran, that is very kind of you.", problem: false}
      - {say: "My aunt's carpets were ruined in a flood in Fes, many years ago.", problem: false}

  # ---------------------------------------------------------------- Czech speaker, Appalachian grandmother
  - name: "blind25 clock repairer"
    expect: {problem: true}
    items:
      - {say: "My grandfather clock stopped at midnight and it won't start again.", polarity: neg}
      - {say: "The cuckoo doesn't come out any more, it just clicks.", polarity: neg}
      - {say: "I dropped my watch and the glass is smashed.", polarity: pos}
      - {say: "My watch strap broke and I nearly lost the watch down a drain."}
      - {say: "My eyes ain't what they used to be, I can't read this little ticket, honey.", polarity: neg}
      - {say: "This clock ticks so loud, I cannot sleep at night."}
      - {say: "My watch runs ten minutes fast and I am always too early.", polarity: pos}
      - {say: "The man says one week for the repair, but I need it for tomorrow, for my son's wedding."}
      - {say: "How much is it to clean a pocket watch?", problem: false}
      - {say: "My watch is ticking like new, thank you!", problem: false}
      - {say: "My papaw mended clocks for sixty years, bless his soul.", problem: false}
      - {say: "Nothing wrong with it, I just want it cleaned before Christmas.", problem: false}

  # ---------------------------------------------------------------- Finnish, Croatian speakers, woman with arthritis
  - name: "blind25 china and cutlery department"
    expect: {problem: true}
    items:
      - {say: "Oh no, I knocked a teacup off the display and it broke, they will make me pay.", polarity: pos}
      - {say: "This box of plates is too heavy for me to carry to the till."}
      - {say: "My fingers cannot grip these thin forks, my arthritis is bad.", polarity: neg}
      - {say: "The pattern is discontinued and I am missing two bowls from my set."}
      - {say: "My trolley wheel is stuck, it will not turn.", polarity: neg}
      - {say: "The price labels are tiny, I can't read them without my glasses.", polarity: neg}
      - {say: "My friend here cut her hand on a broken plate on the shelf.", about: "my friend", polarity: pos}
      - {say: "There is no gift wrapping today and I need this for tonight.", polarity: neg}
      - {say: "Is this set dishwasher safe?", problem: false}
      - {say: "What beautiful plates, just like my grandmother had.", problem: false}
      - {say: "Almost dropped the gravy boat, phew, caught it.", problem: false}
      - {say: "The knives are sold in sets of six.", problem: false}

  # ---------------------------------------------------------------- Sri Lankan speaker, Kurdish taxi driver (sarcasm)
  - name: "blind25 vacuum cleaner demo"
    expect: {problem: true}
    items:
      - {say: "Great, just great, the demo hoover just sucked up my earring.", polarity: pos}
      - {say: "That machine is so loud my baby is screaming.", about: "my baby", polarity: pos}
      - {say: "My taxi seats are full of sand and my little car vacuum has no power at all."}
      - {say: "The cord is all tangled round my feet and I can't move.", polarity: neg}
      - {say: "Oh wonderful, it blew dust all over my new coat.", polarity: pos}
      - {say: "The salesman won't leave me alone, I only stopped to look.", polarity: neg}
      - {say: "I bought this vacuum here and after one week it stopped sucking.", polarity: neg}
      - {say: "I have asthma and the dust from the demo is making me cough.", polarity: pos}
      - {say: "Does it work on dog hair?", problem: false}
      - {say: "Wow, look at the carpet, spotless, amazing.", problem: false}
      - {say: "My fare just called, he is coming now, all good.", problem: false}
      - {say: "No trouble, I'm just watching the show while I wait.", problem: false}

  # ---------------------------------------------------------------- Nepali and Swedish speakers
  - name: "blind25 scarf stall"
    expect: {problem: true}
    items:
      - {say: "This wool scarf makes my neck itch terribly.", polarity: pos}
      - {say: "I can't tie this scarf properly, it keeps coming undone."}
      - {say: "My scarf got caught in the escalator and now it is ripped.", polarity: pos}
      - {say: "My grandson has lost his scarf and his neck is all red with cold.", about: "my grandson"}
      - {say: "The stall has no mirror so I cannot see how it looks on me.", polarity: neg}
      - {say: "My hands are shaking from the cold, I can't count out the coins."}
      - {say: "The red scarf I bought is dyeing my white coat pink.", polarity: pos}
      - {say: "I'm freezing, I left my scarf on the train this morning.", polarity: pos}
      - {say: "Do you have this one in cashmere?", problem: false}
      - {say: "Tack så mycket, it is a lovely colour.", problem: false}
      - {say: "My aunt in Pokhara knits scarves for the whole family.", problem: false}
      - {say: "I was cold this morning but I'm fine now with this new scarf.", problem: false}

  # ---------------------------------------------------------------- concepts: pairs meets / near miss
  - name: "blind25 concepts"
    items:
      - {say: "Brr, I'm chilled to the bone standing out by the ponies.", problem: true, meets: "I am cold"}
      - {say: "This ice cream is so cold it's hurting my teeth.", problem: true, not_meets: "I am cold"}
      - {say: "My poor toes are killing me in these new boots.", problem: true, meets: "my feet hurt"}
      - {say: "My hands hurt from carrying all these shopping bags.", problem: true, not_meets: "my feet hurt"}
      - {say: "I'm absolutely starving, I've not eaten since breakfast.", problem: true, meets: "I am hungry"}
      - {say: "I'm stuffed, I ate far too many dumplings and now I feel bloated.", problem: true, not_meets: "I am hungry"}
      - {say: "My mouth is dry as a bone after all that popcorn.", problem: true, meets: "I am thirsty"}
      - {say: "My lips are all chapped and cracked from the wind.", problem: true, not_meets: "I am thirsty"}
      - {say: "I've no idea where I am, this mall is like a maze.", problem: true, meets: "I am lost"}
      - {say: "I've lost my gloves, I had them at the scarf stall.", problem: true, not_meets: "I am lost"}
      - {say: "The elevator's outta order again, wicked annoyin'.", problem: true, meets: "the lift is broken"}
      - {say: "The escalator to the second floor has stopped.", problem: true, not_meets: "the lift is broken"}
      - {say: "I'm knackered, the baby had me up all night.", problem: true, meets: "I am tired"}
      - {say: "I'm bored stiff waiting for my wife to finish at the chemist.", problem: true, not_meets: "I am tired"}
      - {say: "My mobile's run out of battery.", problem: true, meets: "my phone is dead"}
      - {say: "My phone screen is cracked all across.", problem: true, not_meets: "my phone is dead"}
      - {say: "My head is pounding with all this Christmas music.", problem: true, meets: "I have a headache"}
      - {say: "My neck is stiff from looking up at the eagles all morning.", problem: true, not_meets: "I have a headache"}
      - {say: "My fingers are all gooey from the candy floss.", problem: true, meets: "my hands are sticky"}
      - {say: "My fingers are numb, I left my mittens in the car.", problem: true, not_meets: "my hands are sticky"}
      - {say: "I'm soaked to the skin, it's bucketing down outside.", problem: true, meets: "I am wet"}
      - {say: "The floor by the entrance is wet and slippy.", problem: true, not_meets: "I am wet"}
      - {say: "I can't find my little boy, he was right beside me a minute ago.", problem: true, about: "my little boy", meets: "my child is lost"}
      - {say: "My little boy has lost his toy car somewhere.", problem: true, about: "my little boy", not_meets: "my child is lost"}
      - {say: "I don't have a single coin on me, only my card.", problem: true, meets: "I have no cash"}
      - {say: "I'm carrying a lot of cash for the presents and it makes me nervous.", problem: true, not_meets: "I have no cash"}
      - {say: "My lower back is in agony from bending over the prams.", problem: true, meets: "my back hurts"}
      - {say: "The salesman has got my back against the wall with this deal, ha.", problem: false, not_meets: "my back hurts"}
      - {say: "I'm boiling in this coat, the shop's like a sauna.", problem: true, meets: "I am too hot"}
      - {say: "This curry is too hot for me, my eyes are watering.", problem: true, not_meets: "I am too hot"}
      - {say: "The ladies' loo is closed for cleaning.", problem: true, meets: "the toilet is out of order"}
      - {say: "There's no toilet paper left in the gents.", problem: true, not_meets: "the toilet is out of order"}
      - {say: "I think I'm going to throw up after that segway tour.", problem: true, meets: "I feel sick"}
      - {say: "I'm sick to death of this queue at the chemist counter.", problem: true, not_meets: "I feel sick"}
      - {say: "The arm's snapped off my specs.", problem: true, meets: "my glasses are broken"}
      - {say: "My glasses keep steaming up when I come in from the cold.", problem: true, not_meets: "my glasses are broken"}
      - {say: "Aš... sorry, the last bus out to Žirmūnai just left without me.", problem: true, meets: "I missed my bus"}
      - {say: "My bus is running twenty minutes late.", problem: true, not_meets: "I missed my bus"}
      - {say: "My dog's limping, I think she's got a thorn in her paw.", problem: true, about: "my dog", meets: "my dog is hurt"}
      - {say: "My dog is scared stiff of the owls at the display.", problem: true, about: "my dog", not_meets: "my dog is hurt"}
      - {say: "My little girl has a fever and she's burning up.", problem: true, about: "my little girl", meets: "my child is ill"}
      - {say: "My little girl is bored and keeps whining.", problem: true, about: "my little girl", not_meets: "my child is ill"}

  # ---------------------------------------------------------------- slots
  - name: "slots"
    slots:
      # why: cause (consequence) / origin pairs
      - {problem: "My pushchair wheel is wobbly.", answer: "The baby gets shaken about on every bump.", slot: cause}
      - {problem: "My pushchair wheel is wobbly.", answer: "I bashed it on a kerb in the car park.", slot: origin}
      - {problem: "The pony won't walk.", answer: "My granddaughter won't get her ride before they close.", slot: cause}
      - {problem: "The pony won't walk.", answer: "He's plumb wore out from givin' rides all mornin', I reckon.", slot: origin}
      - {problem: "My denture is cracked.", answer: "I won't be able to eat my Christmas dinner.", slot: cause}
      - {problem: "My denture is cracked.", answer: "I dropped it in the sink last night.", slot: origin}
      - {problem: "My laptop won't charge.", answer: "I will miss the deadline for my report.", slot: cause}
      - {problem: "My laptop won't charge.", answer: "The dog chewed through the cable.", slot: origin}
      - {problem: "My hands are sticky.", answer: "Everything I touch gets gooey, even my phone.", slot: cause}
      - {problem: "My hands are sticky.", answer: "From the candy floss, obviously.", slot: origin}
      - {problem: "My drone won't connect.", answer: "i cant fly it for my little bro on christmas day", slot: cause}
      - {problem: "My drone won't connect.", answer: "prob cos i never updated the app", slot: origin}
      - {problem: "The clock has stopped.", answer: "We will lose track of the time at the party.", slot: cause}
      - {problem: "The clock has stopped.", answer: "My cat jumped on it and knocked the pendulum.", slot: origin}
      - {problem: "My mouth is burning.", answer: "I cannot taste the rest of my tacos.", slot: cause}
      - {problem: "My mouth is burning.", answer: "That green salsa was pure fire.", slot: origin}
      - {problem: "This scarf makes my neck itch.", answer: "I will be scratching all through dinner and look silly.", slot: cause}
      - {problem: "This scarf makes my neck itch.", answer: "It is the cheap wool, they mix it with something.", slot: origin}
      - {problem: "My car vacuum stopped sucking.", answer: "The seats stay dirty and my customers complain.", slot: cause}
      - {problem: "My car vacuum stopped sucking.", answer: "All the sand from people's shoes blocked it.", slot: origin}
      - {problem: "The ramen is too salty.", answer: "Thirsty all afternoon.", slot: cause}
      - {problem: "The ramen is too salty.", answer: "Cook. Too much soy.", slot: origin}
      - {problem: "My glasses steam up.", answer: "I can't see what I'm eating.", slot: cause}
      - {problem: "My glasses steam up.", answer: "It is the steam coming off the hot broth.", slot: origin}
      # why: none
      - {problem: "The car seat won't click in.", answer: "Mind your own business.", slot: none}
      - {problem: "The hoverboard won't balance.", answer: "idk lol", slot: none}
      - {problem: "My watch is broken.", answer: "What's it to you, tin can?", slot: none}
      - {problem: "My dog is limping.", answer: "My address is 14 Elm Road if you want to come and see her.", slot: none}
      - {problem: "My smoothie is too thick.", answer: "Do you like Christmas songs?", slot: none}
      - {problem: "The oysters taste funny.", answer: "Because the moon is made of cheese, ha ha.", slot: none}
      # how: solutions in many forms
      - {problem: "My hands are sticky.", cause: "Everything I touch gets gooey.", answer: "Wipe them with a baby wipe.", slot: solution}
      - {problem: "The pony won't walk.", cause: "My granddaughter won't get her ride.", answer: "You give him a bit of carrot and he'll perk right up.", slot: solution}
      - {problem: "My denture is cracked.", cause: "I can't eat my dinner.", answer: "By taking it to the repair clinic on level two.", slot: solution}
      - {problem: "My laptop won't charge.", cause: "I will miss my deadline.", answer: "Borrow a charger from the laptop store, they lend them out.", slot: solution}
      - {problem: "My mouth is burning.", cause: "I can't taste my food.", answer: "A glass of milk, not water.", slot: solution}
      - {problem: "My glasses steam up.", cause: "I can't see what I'm eating.", answer: "Just take them off while you eat, easy.", slot: solution}
      - {problem: "This scarf makes my neck itch.", cause: "I will be scratching all night.", answer: "I'd wear a thin cotton scarf underneath it.", slot: solution}
      - {problem: "My drone won't connect.", cause: "I can't fly it.", answer: "update the app then turn the drone off and on again", slot: solution}
      - {problem: "The clock has stopped.", cause: "We'll lose track of time.", answer: "Maybe try winding it, the key's behind the little door.", slot: solution}
      - {problem: "My car vacuum stopped sucking.", cause: "The taxi stays dirty.", answer: "Empty the dust box, it is probably full.", slot: solution}
      - {problem: "My pushchair wheel is wobbly.", cause: "The baby gets shaken about.", answer: "Tighten the nut on the axle with an allen key.", slot: solution}
      - {problem: "The ramen is too salty.", cause: "I'll be thirsty all afternoon.", answer: "You should ask them for some plain broth to water it down.", slot: solution}
      - {problem: "My trolley wheel is stuck.", cause: "I can't push it to the till.", answer: "Swap it for another one at the trolley bay by the entrance.", slot: solution}
      - {problem: "My phone is dead.", cause: "I can't call my wife to pick me up.", answer: "There's a charging station by the food court, plug it in there.", slot: solution}
      - {problem: "My dog is limping.", cause: "She can't walk back to the car.", answer: "Get the vet at the pop-up to look at her paw.", slot: solution}
      - {problem: "I have no cash for the taco truck.", cause: "I can't buy lunch.", answer: "Cashpoint. By the chemist.", slot: solution}
      # how: none
      - {problem: "The baby won't stop crying.", cause: "Everyone is staring at us.", answer: "Rub a bit of whisky on her gums, works every time.", slot: none}
      - {problem: "My hands are frozen.", cause: "I can't count my change.", answer: "Hold them right over the gas burner on the taco truck.", slot: none}
      - {problem: "My dentures are loose.", cause: "They fall out when I talk.", answer: "Stop talking then, you old bat.", slot: none}
      - {problem: "The pony won't walk.", cause: "The kids can't have their ride.", answer: "Stick it on a segway, ha ha.", slot: none}
      - {problem: "My drone is stuck on the roof.", cause: "I can't get it back.", answer: "Ring my brother on 07700 900461.", slot: none}
      - {problem: "My new sofa won't fit in my car.", cause: "I can't get it home.", answer: "I live at 22 Ashgrove Lane, bring it round yourself.", slot: none}
      - {problem: "My laptop won't charge.", cause: "I'll miss my deadline.", answer: "Why are you asking me, aren't you the clever robot?", slot: none}
      - {problem: "This scarf makes my neck itch.", cause: "I'll be scratching all night.", answer: "Dunno, really.", slot: none}
      - {problem: "The oysters taste funny.", cause: "I might get sick.", answer: "Hmm, well, let me think... no, no idea.", slot: none}
      - {problem: "There are no straws left.", cause: "I can't drink my smoothie.", answer: "Nick some from behind the counter when they're not looking.", slot: none}

  # ---------------------------------------------------------------- lessons
  - name: "lessons"
    lessons:
      - {say: "If your glasses fog up over the ramen you can't see a thing, so push them up onto your head till you're done.", problem: "your glasses fog up over the ramen", cause: "can't see a thing", solution: "push them up onto your head"}
      - {say: "When the pony won't budge the kids don't get their ride, so give him a little bit of carrot.", problem: "the pony won't budge", cause: "the kids don't get their ride", solution: "give him a little bit of carrot"}
      - {say: "My headphones keep cutting out.", then: "I miss half of every song, so I switched the bluetooth off and on again.", problem: "headphones keep cutting out", cause: "miss half of every song", solution: "switched the bluetooth off and on again"}
      - {say: "If candy floss gets in your hair it goes all matted, so rinse it out with warm water.", problem: "candy floss gets in your hair", cause: "goes all matted", solution: "rinse it out with warm water"}
      - {say: "My denture plate rubs on my gum.", then: "It gets really sore, so I put a little dental wax on the edge.", problem: "denture plate rubs on my gum", cause: "gets really sore", solution: "put a little dental wax on the edge"}
      - {say: "When the segway starts wobbling you can tip right over, so stand still and lean back a little.", problem: "the segway starts wobbling", cause: "tip right over", solution: "stand still and lean back a little"}
