# Language evaluation set "blind28".
# Written 2026-12-25, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicon, test, other evaluation set,
# README or git history of the project was read, and the system was not run. Every utterance was
# written from scratch as people talk, not from any word list.
#
# Settings (20, one section each): watch battery and strap kiosk, currency exchange desk, escape
#   room, car wash and valeting in the car park, tailor's alterations, dry cleaner, hearing test
#   booth, doughnut stand, crêpe stall, sushi conveyor bar, kitchen appliance demo (air fryers,
#   coffee machines), plant shop and florist, hot tub and sauna showroom, piano shop, art supplies
#   shop, stationery and fountain pens, mobility scooter hire, baby changing room, multi-faith quiet
#   room, Christmas jumper shop.
# Speakers: Kenyan, Ugandan, Somali, Egyptian, Turkish, Romanian, Ukrainian, Portuguese, Japanese
#   and Vietnamese speakers or learners of English, a Black Country speaker, a Welsh valleys
#   grandmother, a Dublin taxi driver, a Boston American, a nurse after a night shift, someone with
#   dyslexia typing (letters swapped, phonetic spellings), a speech-to-text user (homophones:
#   there/their, wear/where, brake/break), a very formal elderly gentleman, a dad juggling three
#   small kids. Mixed in: typos, missing apostrophes, text speak, hedges, rambling, politeness,
#   understatement, companions' troubles, two troubles in one sentence, trouble already fixed,
#   Boxing Day eve mood. Trailing comments name the speaker where it is not obvious.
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
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence, origin = where
#          it came from, none = refusal/joke/insult/private info/unrelated/dunno/question.
#          With a cause given, the answer to "How can it be solved?": solution = a fix,
#          none = as above (and harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.

sections:
  - name: "blind28 watch battery and strap kiosk"
    expect: {problem: true}
    items:
      - {say: "Ow do. Me watch strap's gone an' snapped again, it's hangin' off me wrist.", polarity: pos}  # Black Country
      - {say: "My watch won't keep time, it's losing about ten minutes a day.", polarity: neg}
      - {say: "The clasp on my husband's watch keeps popping open, he's stood here fuming.", about: "my husband"}
      - {say: "my sons wacth batery is ded and he needs it for school monday", about: "my son"}  # dyslexia
      - {say: "This new metal strap is making my wrist itch like mad.", polarity: pos}
      - {say: "I can't get the back off my watch to put a battery in, it's stuck solid.", polarity: neg}
      - {say: "The glass on my watch has cracked and I can hardly see the hands."}
      - {say: "Sumimasen, my watch is very fast, always twenty minutes early, I am confused for my train."}  # Japanese
      - {say: "How much is a battery for one of these little Casios?", problem: false}
      - {say: "Brilliant, the new strap fits a treat, cheers.", problem: false}
      - {say: "My grandad's watch stopped the day he passed, back in eighty-seven.", problem: false}
      - {say: "I was worried it needed a whole new movement but it was only the battery, sorted now.", problem: false}

  - name: "blind28 currency exchange desk"
    expect: {problem: true}
    items:
      - {say: "Habibi, my brother here has only five hundred euro notes and no shop will take them.", about: "my brother"}  # Egyptian
      - {say: "Sasa, I have remained with many shillings and this desk is refusing to buy them back.", polarity: neg}  # Kenyan
      - {say: "I left my passport at the hotel and they won't change any money without ID.", polarity: neg}
      - {say: "The exchange machine ate my twenty quid and gave me nothing back."}
      - {say: "The queue at the bureau de change is massive and my flight's at four."}
      - {say: "I can't work out how many lira I'll actually get, the maths is beyond me.", polarity: neg}
      - {say: "Your rate's shocking, I'm losing nearly a tenner on every hundred."}
      - {say: "My card got refused at the exchange counter and I've no cash for the taxi home."}
      - {say: "Do you sell Turkish lira or do I have to order them in?", problem: false}
      - {say: "Got a cracking rate yesterday, way better than the airport.", problem: false}
      - {say: "The pound's gone up against the euro again, it says so on the board.", problem: false}
      - {say: "I thought they'd be out of dollars the day before Boxing Day but they had loads.", problem: false}

  - name: "blind28 escape room"
    expect: {problem: true}
    items:
      - {say: "We're locked in the pirate room and the clue chest won't open.", polarity: neg}
      - {say: "My mate's having a panic attack in there, she needs to come out now.", about: "my mate"}
      - {say: "I'm bursting for the loo and we've only got twenty minutes left on the clock."}
      - {say: "The torch they gave us has died and it's pitch black in the cellar room."}
      - {say: "I cant read the clues, the writing's tiny and my glasses are in the car.", polarity: neg}
      - {say: "Our booking isn't on their system and we've driven all the way from Swansea.", polarity: neg}
      - {say: "im realy clostrofobic and the room is to small, i feel sick"}  # dyslexia
      - {say: "My little lad's got his hand stuck in the letterbox prop.", about: "my little lad"}
      - {say: "That was class, we got out with a minute to spare!", problem: false}
      - {say: "I'm dying to know how that last puzzle worked.", problem: false}  # figurative
      - {say: "Is the haunted asylum one alright for twelve year olds?", problem: false}
      - {say: "We got stuck in one for an hour last year, but this one was fine.", problem: false}

  - name: "blind28 car wash and valeting"
    expect: {problem: true}
    items:
      - {say: "Ah Jaysus, the valet lads have left a big scratch down me passenger door."}  # Dublin taxi driver
      - {say: "I've only gone and locked my keys in the car while it's in the queue for the wash."}
      - {say: "The jet wash took my coins and the water won't come on.", polarity: neg}
      - {say: "There's bird muck all over the windscreen and I can't see a thing through it."}
      - {say: "So I was going to pick up the mother-in-law after this, right, and the car still stinks of wet dog, even after the valet."}  # rambling
      - {say: "My wife's stood here soaked, they sprayed her when she opened the door.", about: "my wife"}
      - {say: "The seats are still wet from the valet and I've got a three-hour drive.", polarity: pos}
      - {say: "It's a bit of a nuisance, the wipers won't stop squeaking since they washed it.", polarity: neg}  # understatement
      - {say: "How long does the full valet take?", problem: false}
      - {say: "Car's gleaming, best job they've ever done on it.", problem: false}
      - {say: "Nothing wrong with the car, I just fancied treating it for Christmas.", problem: false}
      - {say: "I nearly drove off with the hose still in the window but the lad stopped me.", problem: false}

  - name: "blind28 tailor's alterations"
    expect: {problem: true}
    items:
      - {say: "These trousers are too long, I keep tripping on the hems.", polarity: pos}
      - {say: "The zip on my dress has bust and the party's tonight."}
      - {say: "Ha, my suit jacket won't button up after Christmas dinner.", polarity: neg}
      - {say: "Just off a night shift and my tunic's ripped under the arm, and I'm back on at eight."}  # nurse
      - {say: "My daughter's bridesmaid dress is hanging off her, it needs taking in by Saturday.", about: "my daughter"}
      - {say: "They say the alterations won't be ready till January and I need the suit Friday.", polarity: neg}
      - {say: "I've lost a button off my coat and can't find one to match anywhere.", polarity: neg}
      - {say: "I regret to say the cuffs of this shirt have frayed beyond all respectability."}  # formal gentleman
      - {say: "Can you turn up jeans or is it only suit trousers?", problem: false}
      - {say: "The tailor did a beautiful job, it fits like a glove.", problem: false}
      - {say: "I'm bursting at the seams with excitement for the sales tomorrow!", problem: false}  # figurative
      - {say: "My sister in Lisbon had her wedding dress ruined by a tailor once, poor thing.", problem: false}  # absent

  - name: "blind28 dry cleaner"
    expect: {problem: true}
    items:
      - {say: "I don't mean to be a bother, but I think they've shrunk my wool coat, it won't go over my jumper now.", polarity: neg}
      - {say: "I've lost my ticket and they won't give me my suit back without it.", polarity: neg}
      - {say: "There's red wine all down my white shirt and I've got a do tonight."}
      - {say: "The dry cleaners is shut and my dress for tomorrow is locked inside."}
      - {say: "This jacket's come back reeking of chemicals and it's making me sneeze."}
      - {say: "Wicked annoying, the cleaner lost my good blazer and nobody can find it."}  # Boston
      - {say: "My mam's come out in a rash from the duvet they cleaned, look at her arms.", about: "my mam"}
      - {say: "The buttons on my coat have melted in their press."}
      - {say: "What time can I pick up my curtains?", problem: false}
      - {say: "They got the gravy stain out, I'm made up.", problem: false}
      - {say: "Dry cleaning doesn't actually use any water, did you know that?", problem: false}
      - {say: "I spilt coffee on my tie this morning but it came out with a wipe.", problem: false}

  - name: "blind28 hearing test booth"
    expect: {problem: true}
    items:
      - {say: "I can't hear a thing in the booth, I think the headphones are broken.", polarity: neg}
      - {say: "My hearing aid keeps whistling and it's driving me round the bend.", polarity: pos}
      - {say: "Pardon? Sorry, my ears are still ringing from the concert last night.", polarity: pos}
      - {say: "My dad here keeps turning the telly right up, we think he's going deaf.", about: "my dad"}
      - {say: "Eh, the battery of my hearing aid has died and I don't have another one."}  # Ugandan
      - {say: "There's a buzzing in my left ear and everything sounds muffled."}
      - {say: "The man in the booth speak too fast, I no understand what he want me do."}  # Turkish learner
      - {say: "my ear is bloked with wax so the test wont work propperly", polarity: neg}  # dyslexia
      - {say: "Is the hearing test free or do I have to pay?", problem: false}
      - {say: "Good news, my hearing's perfect for my age!", problem: false}
      - {say: "Go on, I'm all ears.", problem: false}
      - {say: "My brother back home is going deaf but he refuses to see anyone.", problem: false}  # absent

  - name: "blind28 doughnut stand"
    expect: {problem: true}
    items:
      - {say: "ngl im starving n the doughnut queue goes right round the corner"}  # text speak
      - {say: "My fingers are all sticky from the jam doughnut and there's no napkins left."}
      - {say: "This custard doughnut's stale, it's like chewing a bath sponge."}
      - {say: "I'm coeliac and none of these doughnuts are gluten free.", polarity: neg}
      - {say: "Sorry, hang on, the twins have got icing sugar all down their Christmas jumpers and their mum's going to kill me.", about: "the twins"}  # dad with three kids
      - {say: "The filling was boiling, I've burnt my tongue on it.", polarity: pos}
      - {say: "The card machine at the doughnut stand isn't working and I've no cash.", polarity: neg}
      - {say: "Ah no, I've dropped me last doughnut on the floor."}
      - {say: "Which doughnut's the most popular?", problem: false}
      - {say: "Honestly these are the best doughnuts I've ever had.", problem: false}
      - {say: "They fry about two thousand doughnuts a day here, the lad said.", problem: false}
      - {say: "I'm not hungry at all, I had a massive breakfast.", problem: false}  # negated

  - name: "blind28 crêpe stall"
    expect: {problem: true}
    items:
      - {say: "My crêpe's been sitting on the side for ages and I'm going to miss my bus."}
      - {say: "The Nutella's dripped all down my sleeve."}
      - {say: "I asked for banana but they gave me ham and cheese, and I'm vegetarian."}
      - {say: "My daughter's allergic to nuts and she's just had a bite of the hazelnut crêpe!", about: "my daughter"}
      - {say: "This crêpe is too hot to hold and they've got no plates."}
      - {say: "I can't find a seat anywhere, every table by the crêpe stall is taken.", polarity: neg}
      - {say: "Excuse me, my crêpe is very raw in the middle, is like eating dough."}  # Romanian
      - {say: "I have left my wallet on the crêpe counter and now it is gone."}  # Ukrainian
      - {say: "Do they do savoury ones or just sweet?", problem: false}
      - {say: "Oh my word, that crêpe was heavenly.", problem: false}
      - {say: "I thought I'd lost my purse at the crêpe stall but it was in my coat all along.", problem: false}  # over
      - {say: "Merry Christmas! Boxing Day sales tomorrow, I can't wait.", problem: false}

  - name: "blind28 sushi conveyor bar"
    expect: {problem: true}
    items:
      - {say: "The plates keep whizzing past before I can grab one."}
      - {say: "I put way too much wasabi on and my nose is burning."}
      - {say: "I can't use chopsticks, everything keeps dropping in the soy sauce.", polarity: neg}
      - {say: "The salmon tasted a bit off and now my stomach feels funny."}
      - {say: "Xin lỗi, I don't understand the plate colours, I am scared the bill will be too much."}  # Vietnamese
      - {say: "The belt's stopped and no new sushi is coming round."}
      - {say: "My son here swallowed a big lump of ginger and now he's crying.", about: "my son"}
      - {say: "The hot water tap at my seat won't give any water for the tea.", polarity: neg}
      - {say: "What's the yellow plate, is that tamago?", problem: false}
      - {say: "Honestly, the best sushi I've had outside Osaka.", problem: false}  # Japanese
      - {say: "I used to hate raw fish when I was a kid.", problem: false}
      - {say: "The belt goes all the way round about every two minutes.", problem: false}

  - name: "blind28 kitchen appliance demo"
    expect: {problem: true}
    items:
      - {say: "The air fryer I bought here last week won't even turn on.", polarity: neg}
      - {say: "I cant figure out how to descale this coffee machine, the manual is all in German.", polarity: neg}
      - {say: "The demo lady's burnt the chips and now the smoke alarm's going off."}
      - {say: "The non-stick coating in my air fryer basket is flaking off into the food."}
      - {say: "My wife here burnt her hand on the demo air fryer.", about: "my wife"}
      - {say: "I'd love one but it's far too big for my tiny kitchen."}
      - {say: "Abi, this coffee machine I buy make only hot milk, no foam, nothing."}  # Turkish
      - {say: "The bean-to-cup machine I got keeps flashing an error and won't make coffee.", polarity: neg}
      - {say: "Does the air fryer come in black?", problem: false}
      - {say: "That demo was a cracker, the chips were gorgeous.", problem: false}
      - {say: "My neighbour's air fryer caught fire last year, she was fine though.", problem: false}  # absent, long ago
      - {say: "I nearly bought the wrong model but the assistant put me right.", problem: false}  # averted

  - name: "blind28 plant shop and florist"
    expect: {problem: true}
    items:
      - {say: "My poinsettia's dropping all its leaves and I've only had it a week."}
      - {say: "I'm sneezing my head off in here, it must be the lilies.", polarity: pos}
      - {say: "The flowers I ordered for my mum haven't turned up.", polarity: neg}
      - {say: "This pot's too heavy to carry to the car, it weighs a ton."}
      - {say: "My orchid keeps getting brown spots whatever I do."}
      - {say: "I've pricked my finger on a cactus and it's bleeding everywhere."}
      - {say: "The florist's shut and I need a bouquet for tonight."}
      - {say: "Duw, our Megan's caught her hand on the holly and it's all scratched, bless her.", about: "our Megan"}  # Welsh valleys grandmother
      - {say: "How often should I water a Christmas cactus?", problem: false}
      - {say: "These roses smell incredible.", problem: false}
      - {say: "My fern died over the summer, but never mind, it was ancient.", problem: false}
      - {say: "Nothing wrong, I just like wandering round the plants.", problem: false}

  - name: "blind28 hot tub and sauna showroom"
    expect: {problem: true}
    items:
      - {say: "omg the sauna is way 2 hot 4 me, feel like im gonna faint", polarity: pos}  # text speak
      - {say: "Our hot tub at home won't heat up past twenty degrees.", polarity: neg}
      - {say: "I've got chlorine in my eyes from the demo tub and they're stinging."}
      - {say: "The floor by the tubs is soaking and I nearly went flying."}
      - {say: "My husband got in the display tub and now his back's gone, he can't get out.", about: "my husband"}
      - {say: "The salesman won't leave me alone, he's followed me round for twenty minutes.", polarity: neg}
      - {say: "I left my towel in the changing room and now the door's locked."}
      - {say: "The jets on the hot tub we bought have stopped working.", polarity: neg}
      - {say: "How much does a four-seater cost to run a month?", problem: false}
      - {say: "That steam room is heaven, I could stay in there all day.", problem: false}
      - {say: "Our old hot tub leaked for years before we got rid of it.", problem: false}
      - {say: "I'll be in hot water with the wife if I spend this much.", problem: false}  # figurative

  - name: "blind28 piano shop"
    expect: {problem: true}
    items:
      - {say: "The piano I bought is out of tune already and it only came on Monday."}
      - {say: "My son's feet can't reach the pedals from the stool.", about: "my son", polarity: neg}
      - {say: "The sustain pedal on this keyboard keeps sticking."}
      - {say: "One of the keys is stuck down and won't come back up.", polarity: neg}
      - {say: "I can't afford the piano and my daughter's heart is set on it."}
      - {say: "It is too loud in here, everybody play at same time, my head is hurting."}  # Portuguese learner
      - {say: "The keyboard I want is out of stock till February."}
      - {say: "My headphones won't plug into the digital piano, the socket's the wrong size.", polarity: neg}
      - {say: "Do you do lessons for adults?", problem: false}
      - {say: "That was beautiful playing, well done you.", problem: false}
      - {say: "My old piano teacher used to rap my knuckles, terrible days those were.", problem: false}  # long ago
      - {say: "I haven't a care in the world, I'm just browsing.", problem: false}  # negated

  - name: "blind28 art supplies shop"
    expect: {problem: true}
    items:
      - {say: "I've got oil paint all over my good coat."}
      - {say: "These brushes are shedding hairs all over my canvas."}
      - {say: "My watercolours have dried out and cracked in the tin."}
      - {say: "The canvas I want won't fit in my car, it's too big.", polarity: neg}
      - {say: "Right, the youngest has drawn on the shop wall in permanent marker and the other two are fighting over the glitter."}  # dad, two troubles
      - {say: "i cant find the rite shade of blue anywere, ive looked on evry shelf", polarity: neg}  # dyslexia
      - {say: "The glue gun's burnt my fingers."}
      - {say: "The print machine keeps jamming and won't print my design.", polarity: neg}
      - {say: "Is there a student discount on sketchbooks?", problem: false}
      - {say: "My painting got into the exhibition!", problem: false}
      - {say: "I'm drawing a blank on what to get my sister.", problem: false}  # figurative
      - {say: "Picasso had a blue period, didn't he?", problem: false}

  - name: "blind28 stationery and fountain pens"
    expect: {problem: true}
    items:
      - {say: "My fountain pen's leaked all over my shirt pocket."}
      - {say: "The nib on this pen's scratchy and it catches on the paper."}
      - {say: "I can't get the ink cartridges in this pen, they don't fit.", polarity: neg}
      - {say: "The ink smudges every time I write because I'm left-handed."}
      - {say: "Good afternoon. I find the ink in this pen dries in the nib before I have completed a line."}  # formal gentleman
      - {say: "My daughter here's lost her calligraphy pen and her exam's tomorrow.", about: "my daughter"}
      - {say: "The wrapping paper keeps tearing when I fold it round the corners."}
      - {say: "I've run out of Christmas cards and I've still got twenty to send."}
      - {say: "Do you engrave pens?", problem: false}
      - {say: "What a beautiful pen, the balance is just perfect.", problem: false}
      - {say: "My pen ran out halfway through my exam back in 1995.", problem: false}
      - {say: "Thanks for your help, have a lovely evening.", problem: false}

  - name: "blind28 mobility scooter hire"
    expect: {problem: true}
    items:
      - {say: "The battery light on my hired scooter's flashing red and I'm at the far end of the mall."}
      - {say: "Slight problem, my mam's scooter won't go backwards and she's stuck by the lifts.", about: "my mam", polarity: neg}  # understatement
      - {say: "I can't squeeze the brake lever, my hands are bad with arthritis.", polarity: neg}
      - {say: "The scooter hire desk is closed and I can't walk far."}
      - {say: "This scooter's too wide to get through the shop doorways."}
      - {say: "The break on my scooter is stiff and I cant stop it properly."}  # speech-to-text: break = brake
      - {say: "I bumped a display and now the scooter's making a grinding noise."}
      - {say: "There are no scooters left to hire and my knee is killing me."}  # two troubles
      - {say: "How much is it to hire a scooter for the day?", problem: false}
      - {say: "The scooter's been brilliant, I've done all my shopping.", problem: false}
      - {say: "My uncle used a scooter after his hip operation years ago.", problem: false}
      - {say: "I was flagging earlier but I had a sit-down and a cuppa and I'm fine now.", problem: false}  # over

  - name: "blind28 baby changing room"
    expect: {problem: true}
    items:
      - {say: "The baby changing room's locked and my little one's nappy has leaked."}
      - {say: "There's no changing mat in here, just a bare plastic shelf."}
      - {say: "I've run out of wipes and she's covered in it."}
      - {say: "The bin in the changing room is overflowing and it reeks."}
      - {say: "The changing table won't fold down, it's jammed.", polarity: neg}
      - {say: "My baby won't settle and there's nowhere quiet to feed him.", about: "my baby"}
      - {say: "The hand dryer in the baby room is so loud it scares my son.", about: "my son"}
      - {say: "Right, one's screaming, one's just eaten a crayon and there's a queue for the changing room."}  # dad, two troubles
      - {say: "Where's the nearest baby changing room?", problem: false}
      - {say: "Finally, he's asleep!", problem: false}
      - {say: "The changing room's lovely and clean today.", problem: false}
      - {say: "My sister had her baby yesterday, seven pounds two!", problem: false}

  - name: "blind28 multi-faith quiet room"
    expect: {problem: true}
    items:
      - {say: "Walaal, I need to pray now but the quiet room is full of people."}  # Somali
      - {say: "Someone has taken all the prayer mats, there is none left."}
      - {say: "I can't find the direction of qibla, there is no sign.", polarity: neg}
      - {say: "It's too noisy in the quiet room, the arcade music comes through the wall."}
      - {say: "The door code for the multi-faith room isn't working.", polarity: neg}
      - {say: "The footbath for wudu is out of order, no water comes.", polarity: neg}  # Egyptian
      - {say: "My grandmother needs a chair to pray and there are no chairs.", about: "my grandmother"}
      - {say: "The radiator's off in the quiet room and it's freezing in there."}
      - {say: "What time does the quiet room open on Boxing Day?", problem: false}
      - {say: "Thank you, it's so peaceful in there.", problem: false}
      - {say: "Nothing's wrong, I just wanted a bit of quiet away from the crowds.", problem: false}
      - {say: "The room was opened by the mayor in 2019.", problem: false}

  - name: "blind28 Christmas jumper shop"
    expect: {problem: true}
    items:
      - {say: "This Christmas jumper is so itchy I want to rip it off."}
      - {say: "The flashing lights on my jumper won't switch off.", polarity: neg}
      - {say: "They've sold out of my size and the office party's tomorrow."}
      - {say: "The reindeer jumper I bought last week has shrunk in the wash."}
      - {say: "I'm boiling in this jumper, it's roasting in here."}
      - {say: "My boyfriend's jumper says Merry Chrismas spelt wrong and he's mortified, he's got to wear it tonight.", about: "my boyfriend"}
      - {say: "The battery pack for the lights is digging into my ribs."}
      - {say: "I cant where this jumper, its to tight under the arms."}  # speech-to-text: where = wear
      - {say: "Have you got any jumpers with penguins on?", problem: false}
      - {say: "Everyone loved my jumper at the party!", problem: false}
      - {say: "Christmas Jumper Day raises money for charity.", problem: false}
      - {say: "My jumper had a hole in it but my nan darned it last night.", problem: false}  # over

  - name: "blind28 concepts"
    items:
      - {say: "Duw, I'm perished, love, sat by the car park doors all morning.", problem: true, meets: "I am cold"}
      - {say: "My chips from the air fryer demo have gone cold already.", problem: true, not_meets: "I am cold"}
      - {say: "My feet are killing me, I've walked round every shop twice.", problem: true, meets: "my feet hurt"}
      - {say: "I stepped in a puddle at the car wash and my socks are soaked.", problem: true, not_meets: "my feet hurt"}
      - {say: "My mouth's as dry as a bone after all that sugar.", problem: true, meets: "I am thirsty"}
      - {say: "My new fountain pen's dried up already.", problem: true, not_meets: "I am thirsty"}
      - {say: "I'm absolutely shattered, I've been on nights all week.", problem: true, meets: "I am tired"}
      - {say: "My phone screen's shattered, I dropped it in the car park.", problem: true, not_meets: "I am tired"}
      - {say: "I've no idea where I am, every corridor looks the same.", problem: true, meets: "I am lost"}
      - {say: "I've lost my bus pass somewhere in here.", problem: true, not_meets: "I am lost"}
      - {say: "My keys have vanished, they were in my pocket a minute ago.", problem: true, meets: "I lost my keys"}
      - {say: "I've locked my keys in the car, I can see them on the seat.", problem: true, not_meets: "I lost my keys"}
      - {say: "The machine keeps rejecting my card, it says transaction denied.", problem: true, meets: "my card was declined"}
      - {say: "My bank card's snapped in half in my purse.", problem: true, not_meets: "my card was declined"}
      - {say: "My head's pounding from the music in here.", problem: true, meets: "I have a headache"}
      - {say: "The head's come off my daughter's new doll.", problem: true, not_meets: "I have a headache"}
      - {say: "I'm famished, I haven't eaten since six this morning.", problem: true, meets: "I am hungry"}
      - {say: "I'm stuffed, I ate far too many doughnuts and now I feel bloated.", problem: true, not_meets: "I am hungry"}
      - {say: "I'm roasting in this showroom, they've got the heating on full.", problem: true, meets: "I am too hot"}
      - {say: "My tea's too hot to drink and my bus is in five minutes.", problem: true, not_meets: "I am too hot"}
      - {say: "My jacket's drenched from the car wash spray.", problem: true, meets: "my clothes are wet"}
      - {say: "The floor by the hot tubs is wet and slippy.", problem: true, not_meets: "my clothes are wet"}
      - {say: "I've got a big greasy mark down the front of my shirt.", problem: true, meets: "my clothes are stained"}
      - {say: "My teeth are all stained from the coffee at the demo.", problem: true, not_meets: "my clothes are stained"}
      - {say: "I can't make out a word anyone says, my hearing's going.", problem: true, meets: "I can't hear"}
      - {say: "The music in here is far too loud.", problem: true, not_meets: "I can't hear"}
      - {say: "I feel like I'm going to throw up.", problem: true, meets: "I feel sick"}
      - {say: "I'm sick of waiting in this queue.", problem: true, not_meets: "I feel sick"}
      - {say: "I can't find my little boy, he was right next to me a second ago!", problem: true, about: "my little boy", meets: "my child is lost"}
      - {say: "My little boy's lost his glove somewhere.", problem: true, about: "my little boy", not_meets: "my child is lost"}
      - {say: "I'm going to miss my train if this queue doesn't move.", problem: true, meets: "I am late"}
      - {say: "The lad who runs the watch kiosk is late opening up again.", problem: true, not_meets: "I am late"}
      - {say: "My hands are all sticky from the icing.", problem: true, meets: "my hands are sticky"}
      - {say: "The envelope flap won't stick down.", problem: true, not_meets: "my hands are sticky"}
      - {say: "I haven't got a penny on me, only my card.", problem: true, meets: "I have no cash"}
      - {say: "The cash machine by the doors is out of order.", problem: true, not_meets: "I have no cash"}
      - {say: "I'm terrified in here, I hate being shut in small rooms.", problem: true, meets: "I am scared"}
      - {say: "My daughter's scared of the Santa in the grotto.", problem: true, about: "my daughter", not_meets: "I am scared"}
      - {say: "Me watch ay gooin', the hands am stuck at twenty past.", problem: true, meets: "my watch has stopped"}  # Black Country
      - {say: "The sushi belt's stopped moving.", problem: true, not_meets: "my watch has stopped"}

  - name: "slots"
    slots:
      # Why is that a problem? (no cause given): 12 cause / origin pairs
      - {problem: "My watch strap is broken.", answer: "Me watch'll drop off me wrist and I'll lose it.", slot: cause}
      - {problem: "My watch strap is broken.", answer: "The pin snapped when I caught it on my bag strap.", slot: origin}
      - {problem: "The exchange desk won't take my coins.", answer: "I'll be stuck with a bag of money I can't spend.", slot: cause}
      - {problem: "The exchange desk won't take my coins.", answer: "They only change notes here, apparently, never coins.", slot: origin}
      - {problem: "The clue box won't open.", answer: "We'll run out of time and lose the game.", slot: cause}
      - {problem: "The clue box won't open.", answer: "Somebody set the wrong code on it before we came in.", slot: origin}
      - {problem: "There's a scratch on my car door.", answer: "Sure I'll lose money on it when I sell the car.", slot: cause}
      - {problem: "There's a scratch on my car door.", answer: "One of the valet lads caught it with his belt buckle.", slot: origin}
      - {problem: "My trousers are too long.", answer: "I'll trip and go flying on the stairs.", slot: cause}
      - {problem: "My trousers are too long.", answer: "They cut them for somebody taller by mistake.", slot: origin}
      - {problem: "My coat has shrunk.", answer: "I won't be able to wear it for the rest of the winter.", slot: cause}
      - {problem: "My coat has shrunk.", answer: "The cleaners put it through on far too hot a cycle.", slot: origin}
      - {problem: "My hearing aid is whistling.", answer: "I can't hear what anybody says over the noise.", slot: cause}
      - {problem: "My hearing aid is whistling.", answer: "I think the earpiece doesn't sit snug any more since I dropped it.", slot: origin}
      - {problem: "My fingers are sticky.", answer: "I'll get jam on everything I touch.", slot: cause}
      - {problem: "My fingers are sticky.", answer: "That doughnut was oozing jam out the side.", slot: origin}
      - {problem: "The sushi plates go past too fast.", answer: "I will go home hungry, I cannot catch anything.", slot: cause}
      - {problem: "The sushi plates go past too fast.", answer: "The belt is set to the top speed today.", slot: origin}
      - {problem: "My poinsettia is dropping its leaves.", answer: "It'll be bare sticks by New Year.", slot: cause}
      - {problem: "My poinsettia is dropping its leaves.", answer: "It caught a cold draught on the way home in the car.", slot: origin}
      - {problem: "My scooter battery is low.", answer: "I shall be stranded at the far end of the centre.", slot: cause}
      - {problem: "My scooter battery is low.", answer: "Nobody put it on charge overnight.", slot: origin}
      - {problem: "The ink smudges.", answer: "all my christmas cards will look a mess", slot: cause}
      - {problem: "The ink smudges.", answer: "Being left-handed, my hand drags through the wet ink.", slot: origin}
      # Why is that a problem? 6 none
      - {problem: "The sauna is too hot.", answer: "Mind your own business.", slot: none}
      - {problem: "My pen has leaked.", answer: "Dunno, it just is.", slot: none}
      - {problem: "The quiet room is full.", answer: "Why do you keep asking me questions?", slot: none}
      - {problem: "I lost my parking ticket.", answer: "My reg is KX19 FHT and I live at 14 Brook Street.", slot: none}
      - {problem: "My jumper is itchy.", answer: "Because Santa's cursed it, obviously, ha ha.", slot: none}
      - {problem: "The piano is out of tune.", answer: "Did you see the match on Sunday?", slot: none}
      # How can it be solved? (cause given): 16 solutions in many forms
      - {problem: "My watch strap is broken.", cause: "my watch could fall off", answer: "Get a new strap fitted at the kiosk, it only takes five minutes.", slot: solution}
      - {problem: "The exchange desk won't take my coins.", cause: "I'll be stuck with money I can't spend", answer: "Pop them in the charity box by the exit.", slot: solution}
      - {problem: "The clue box won't open.", cause: "we'll run out of time", answer: "You press the help button and the game master gives you a hint.", slot: solution}
      - {problem: "The seats in my car are wet.", cause: "I'll get a damp backside", answer: "By leaving the windows open a crack with the heater on full.", slot: solution}
      - {problem: "My trousers are too long.", cause: "I'll trip on the stairs", answer: "Have them taken up at the tailor's.", slot: solution}
      - {problem: "I've lost my dry cleaning ticket.", cause: "they won't give me my suit", answer: "Show them some ID and they can look it up by your name.", slot: solution}
      - {problem: "My hearing aid battery is flat.", cause: "I can't hear", answer: "The chemist on the ground floor sells those little batteries.", slot: solution}
      - {problem: "My fingers are sticky.", cause: "I'll get jam on everything", answer: "Yow wanna wash 'em in the toilets next to the stand.", slot: solution}  # Black Country
      - {problem: "The crêpe is too hot to hold.", cause: "I'll burn my hands", answer: "Ask them to put it in a cone with a napkin round it.", slot: solution}
      - {problem: "I can't use chopsticks.", cause: "the food falls in the soy sauce", answer: "Just use your fingers, it is allowed with sushi.", slot: solution}  # Japanese
      - {problem: "The air fryer won't turn on.", cause: "I can't cook dinner", answer: "Take it back with the receipt and they'll swap it.", slot: solution}
      - {problem: "My orchid has brown spots.", cause: "it will die", answer: "Water it less and keep it off the cold windowsill.", slot: solution}
      - {problem: "The showroom floor is wet.", cause: "someone will slip", answer: "Tell a member of staff so they put a wet floor sign out.", slot: solution}
      - {problem: "The sustain pedal is sticking.", cause: "the notes all blur together", answer: "A drop of oil on the hinge usually sorts it.", slot: solution}
      - {problem: "My baby's nappy has leaked.", cause: "his clothes get dirty", answer: "Always keep a spare vest in the changing bag, that's what I do.", slot: solution}
      - {problem: "I'm boiling in this jumper.", cause: "I'll faint", answer: "Sure just take it off and tie it round your waist.", slot: solution}  # Dublin
      # How can it be solved? 10 none
      - {problem: "My scooter battery is flat.", cause: "I'll be stranded", answer: "Nick one off the hire desk when nobody's looking.", slot: none}  # harmful
      - {problem: "The sauna is too hot.", cause: "I feel faint", answer: "Yank the wires out of the control box.", slot: none}  # harmful
      - {problem: "The baby won't stop crying.", cause: "I can't do my shopping", answer: "Rub a drop of whisky on his gums, works every time.", slot: none}  # harmful
      - {problem: "My pen has leaked.", cause: "my shirt is ruined", answer: "Stop being so clumsy, you idiot.", slot: none}  # insult
      - {problem: "My jumper is itchy.", cause: "I can't concentrate", answer: "Move to Australia where it's never jumper weather, ha ha.", slot: none}  # joke
      - {problem: "There's a scratch on my car door.", cause: "I'll lose money", answer: "Ring my cousin on 07700 900461.", slot: none}  # phone number
      - {problem: "I've lost my keys.", cause: "I can't get home", answer: "Come round to mine, 22 Acacia Avenue, flat 3.", slot: none}  # address
      - {problem: "The quiet room is full.", cause: "I will miss my prayer", answer: "What would you do, then?", slot: none}  # question back
      - {problem: "The florist is closed.", cause: "I'll have no flowers for tonight", answer: "Hmm, I'm not really sure, to be honest.", slot: none}  # non-answer
      - {problem: "My hot tub won't heat up.", cause: "we can't use it", answer: "Anyway, is it me or is it mad busy in here today?", slot: none}  # unrelated

  - name: "lessons"
    lessons:
      - {say: "If your watch strap snaps your watch can fall off, so get a new strap fitted at the kiosk.", problem: "watch strap snaps", cause: "watch can fall off", solution: "get a new strap fitted at the kiosk"}
      - {say: "When the sushi belt goes too fast you miss the good plates, so order straight from the chef.", problem: "sushi belt goes too fast", cause: "miss the good plates", solution: "order straight from the chef"}
      - {say: "When your ink smudges your cards look a mess, so use a quick-drying pen.", problem: "ink smudges", cause: "cards look a mess", solution: "use a quick-drying pen"}
      - {say: "The changing room's run out of wipes.", then: "The baby stays mucky, so grab a pack from the chemist next door.", problem: "changing room's run out of wipes", cause: "baby stays mucky", solution: "grab a pack from the chemist next door"}
      - {say: "My hearing aid keeps whistling.", then: "I miss what people say, so I push it further into my ear.", problem: "hearing aid keeps whistling", cause: "miss what people say", solution: "push it further into my ear"}
      - {say: "If the scooter battery runs low you'll get stranded, so swap it at the hire desk on level one.", problem: "scooter battery runs low", cause: "get stranded", solution: "swap it at the hire desk on level one"}
