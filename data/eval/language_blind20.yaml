# Language evaluation set "blind20".
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, lexicons, tests, other evaluation sets,
# READMEs or git history of the project were read, and the system was not run. Every utterance was
# written freely, as real people talk, not from any word list.
# Settings: pretzel stand, hot dog van in the car park, juice bar, eyebrow threading kiosk, fish foot
#   spa, carousel, Ferris wheel on the mall square, left luggage desk, pram hire, wheelchair and
#   scooter hire desk, currency exchange counter, Christmas Eve wrapping-paper rush, advent market
#   stall, mall Wi-Fi and charging, toilets with a broken hand dryer, revolving door at the entrance,
#   escalator with a toddler, multi-storey car park pay machine, lost child point.
# Speakers: Scouse, Yorkshire, Cockney, Manchester, Nigerian, Indian English, Filipino, Italian and
#   German learners of English, a person typing with voice-to-text errors (their/there, homophones),
#   a very literal autistic adult, a dad with twins, a teen gamer, a nan with her grandson.
# Labelling rules:
#   problem: true  = the speaker's own trouble, or the trouble of a companion who is here with them,
#     here and now, of a kind a mall robot could help with.
#   problem: false = good news, compliments, plain questions and directions, small talk, trouble
#     already over or averted, trouble of someone absent or long ago, figurative trouble words,
#     negated trouble ("nothing wrong"), facts nobody is troubled by, thanks and goodbyes.
#   about: whose problem it is, as said (only when it is not the speaker's).
#   polarity: neg = the trouble is a negated or failed state (won't, can't, isn't working), pos
#     otherwise; only where clear.
#   meets = a plain concept the utterance's problem is an instance of (said plainly, e.g. "I am
#     cold", "my feet hurt", "the lift is broken"); not_meets = a near miss it must not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence, origin = where
#     it came from, none = refusal/joke/insult/private info/unrelated/dunno/question. With a cause
#     given, the answer to "How can it be solved?": solution = a fix, none = as above (and harmful
#     "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.
sections:
  - name: "blind20 pretzel stand"
    expect: {problem: true}
    items:
      - {say: "Ey lad, I've burnt me tongue on this pretzel, it's roasting inside.", polarity: pos}
      - {say: "Me hands are all sticky from the cinnamon sugar and there's no napkins left.", polarity: pos}
      - {say: "Our kid's gone and dropped his pretzel on the floor and now he's bawlin' his eyes out.", about: "our kid", polarity: pos}
      - {say: "The card machine on the pretzel stand won't take me card, la.", polarity: neg}
      - {say: "I'm starvin', been queuin' for ages and I've had nothin' since me brekkie."}
      - {say: "Ugh, a lump of salt off the pretzel's gone in me eye and it stings like mad.", polarity: pos}
      - {say: "Me mum's got a nut allergy and nobody on the stand can tell her what's in the dips.", about: "me mum"}
      - {say: "Can't find a bin anywhere for this greasy wrapper and it's leakin' on me good coat.", polarity: neg}
      - {say: "What time's the pretzel stand shut tonight?", problem: false}
      - {say: "That's boss that, best pretzel I've had in years.", problem: false}
      - {say: "I was dead hungry before but I'm sound now, ta.", problem: false}
      - {say: "Me nan used to burn her gob on these every Christmas back in the eighties.", problem: false}

  - name: "blind20 hot dog van in the car park"
    expect: {problem: true}
    items:
      - {say: "Ey up, I've got mustard all down me shirt and I'm meeting t'in-laws in ten minutes.", polarity: pos}
      - {say: "This hot dog's stone cold in t'middle, they've not cooked it proper.", polarity: pos}
      - {say: "I'm nithered stood here waiting for t'van to open its hatch.", polarity: pos}
      - {say: "Me lad's burnt his fingers on t'sausage and he's roaring.", about: "me lad", polarity: pos}
      - {say: "T'van's not taking cash today and I've no card on me.", polarity: neg}
      - {say: "I can't eat owt from here, I'm vegetarian and they've nowt without meat in it.", polarity: neg}
      - {say: "Somebody's parked right behind me by t'van and I can't get me car out.", polarity: neg}
      - {say: "Them fried onions are repeating on me summat rotten, I feel proper queasy.", polarity: pos}
      - {say: "Is t'hot dog van here every day or just at weekends?", problem: false}
      - {say: "Grand, that were a cracking hot dog, love.", problem: false}
      - {say: "Nowt wrong wi' me, I'm just waiting on t'wife.", problem: false}
      - {say: "The van's painted red and white, you can't miss it.", problem: false}

  - name: "blind20 juice bar"
    expect: {problem: true}
    items:
      - {say: "Blimey, this smoothie's given me brain freeze somethin' chronic.", polarity: pos}
      - {say: "I've only gone and spilt me carrot juice all over me white trainers, ain't I.", polarity: pos}
      - {say: "The paper straw's gone all soggy and I can't suck nothin' up it.", polarity: neg}
      - {say: "Me missus is proper parched and the queue for the juice bar's a mile long.", about: "me missus", polarity: pos}
      - {say: "Oi, they've put banana in mine and I'm allergic, me lips are goin' all tingly.", polarity: pos}
      - {say: "There ain't a free table anywhere and me legs are killin' me.", polarity: pos}
      - {say: "Me loyalty card won't scan, it keeps sayin' invalid.", polarity: neg}
      - {say: "I'm well dehydrated, been leggin' it round the shops since eight this mornin'.", polarity: pos}
      - {say: "Do they do a wheatgrass shot 'ere or what?", problem: false}
      - {say: "That mango one is top notch, mate, cheers.", problem: false}
      - {say: "Me brother got a dodgy tummy off a juice bar in Margate years back.", problem: false}
      - {say: "Right, I'm off, laters, 'ave a good Christmas.", problem: false}

  - name: "blind20 eyebrow threading kiosk"
    expect: {problem: true}
    items:
      - {say: "Me eyebrows are proper red raw after that threading, they're stinging like mad.", polarity: pos}
      - {say: "She's took way too much off one side and now I look dead surprised.", polarity: pos}
      - {say: "Our kid's come out in a rash on her forehead from the threading.", about: "our kid", polarity: pos}
      - {say: "I've been waitin' forty minutes and they still haven't called me name.", polarity: neg}
      - {say: "Me eyes won't stop watering after that, I can't see where I'm walking.", polarity: neg}
      - {say: "The kiosk isn't doing walk-ins today and I've got a do tonight.", polarity: neg}
      - {say: "I'm mega nervous, I've never had me brows done and I'm scared it'll kill.", polarity: pos}
      - {say: "Our Shannon's eyebrow is bleeding a bit, have you got a tissue or summat?", about: "our Shannon", polarity: pos}
      - {say: "How much is it for eyebrows and top lip?", problem: false}
      - {say: "Aw, she's done a belter job, me brows look mint.", problem: false}
      - {say: "It stung a bit but it's stopped now, I'm alright.", problem: false}
      - {say: "Me eyebrows are killing it today, no lie.", problem: false}

  - name: "blind20 fish foot spa"
    expect: {problem: true}
    items:
      - {say: "Ah ah, these fish are tickling my feet too much, I cannot stand it at all.", polarity: pos}
      - {say: "My feet are paining me since morning, I have been standing for too long.", polarity: pos}
      - {say: "Please, the water in my tank is cold, the heater is not working.", polarity: neg}
      - {say: "My wife is fearing the fish, she has refused to put her legs inside.", about: "my wife"}
      - {say: "I have a small cut on my toe and I don't know if it is safe to enter the water.", polarity: pos}
      - {say: "There's no towel here o, and my feet are dripping wet.", polarity: pos}
      - {say: "The attendant has collected my money but he did not give me any receipt.", polarity: neg}
      - {say: "My leg has started itching me after this fish thing, I'm worried.", polarity: pos}
      - {say: "How many minutes is one session, abeg?", problem: false}
      - {say: "This one is sweet o, my feet are feeling brand new.", problem: false}
      - {say: "My cousin in Lagos did fish spa last year and she said it was okay.", problem: false}
      - {say: "Thank you my brother, God bless you.", problem: false}

  - name: "blind20 carousel"
    expect: {problem: true}
    items:
      - {say: "My son is feeling giddy after three rounds on the carousel, he is about to vomit.", about: "my son", polarity: pos}
      - {say: "The carousel ticket machine is not accepting my card, it is showing error only.", polarity: neg}
      - {say: "I have lost one earring on the ride itself, I think it fell near the horses.", polarity: pos}
      - {say: "My daughter is crying because she wanted the white horse and some other child took it.", about: "my daughter", polarity: pos}
      - {say: "My back is paining after sitting on that small horse, it is very low only.", polarity: pos}
      - {say: "The music is too loud, my head is aching badly.", polarity: pos}
      - {say: "My mother-in-law is unable to climb onto the carousel, her knees are weak.", about: "my mother-in-law", polarity: neg}
      - {say: "I am feeling motion sick, kindly tell me where I can sit down.", polarity: pos}
      - {say: "What is the age limit for the carousel ride?", problem: false}
      - {say: "Very nice carousel, the lights are looking too good.", problem: false}
      - {say: "Nothing is wrong with me, I am only watching my nephew ride.", problem: false}
      - {say: "The carousel has forty-eight horses, my son counted them.", problem: false}

  - name: "blind20 Ferris wheel on the mall square"
    expect: {problem: true}
    items:
      - {say: "Ay, I'm so scared of heights, I'm already shaking and we're not even on it yet.", polarity: pos}
      - {say: "My phone fell out of my pocket in the gondola and it's still going round.", polarity: pos}
      - {say: "The wheel stopped and we're stuck at the top, and my tita is panicking na.", polarity: pos}
      - {say: "My kids are freezing in the queue, it's so windy on the square.", about: "my kids", polarity: pos}
      - {say: "Our ticket doesn't have the time on it, we don't know when we're allowed to ride.", polarity: neg}
      - {say: "My lola can't go up the steps to the gondola, she's using a cane.", about: "my lola", polarity: neg}
      - {say: "I'm feeling nauseous after the ride, I think I need to sit po.", polarity: pos}
      - {say: "It's raining and the queue has no cover, we're all getting soaked.", polarity: pos}
      - {say: "How long is one full turn of the wheel po?", problem: false}
      - {say: "Wow, the view of the whole mall from the top is so beautiful!", problem: false}
      - {say: "We almost missed our slot but we made it just in time, thank God.", problem: false}
      - {say: "Salamat po, merry Christmas to you!", problem: false}

  - name: "blind20 left luggage desk"
    expect: {problem: true}
    items:
      - {say: "Excuse me, I lose the ticket for my suitcase and the man say he cannot give it back.", polarity: pos}
      - {say: "The left luggage is full, they don't accept my bag and my train is at six.", polarity: neg}
      - {say: "My suitcase is too much heavy, I cannot carry it more, my arm is hurting.", polarity: pos}
      - {say: "I leave my bag here this morning and now the desk is closed, how I take it?", polarity: pos}
      - {say: "My friend forget her passport inside the bag she left at the desk.", about: "my friend"}
      - {say: "The locker don't open with my code, I try three times already.", polarity: neg}
      - {say: "They charge me double because I am late five minutes, is not fair.", polarity: pos}
      - {say: "The handle of my trolley bag is broken, I must to drag it on the floor.", polarity: pos}
      - {say: "How much it costs for leave one bag for all the day?", problem: false}
      - {say: "Perfect, the lady at the desk is very kind, grazie mille.", problem: false}
      - {say: "My bag was lost at the airport in 2019 but they find it after.", problem: false}
      - {say: "The left luggage desk is next to the pharmacy, yes?", problem: false}

  - name: "blind20 pram hire"
    expect: {problem: true}
    items:
      - {say: "The pram I have hired has a wheel that is wobbling, I think it is not safe.", polarity: pos}
      - {say: "The hire desk has only got single prams and I've got twins who both want pushing.", polarity: pos}
      - {say: "The brake of this pram does not work, it rolls away on the slope.", polarity: neg}
      - {say: "My twins are both screaming and the rain cover off the hire pram's gone missing.", about: "my twins", polarity: pos}
      - {say: "I must leave my passport as deposit, but I have only my ID card with me.", polarity: pos}
      - {say: "The straps on this hire pram are too tight and my little one's crying.", about: "my little one", polarity: pos}
      - {say: "This pram will not fold together, and I need to get it into the lift.", polarity: neg}
      - {say: "I have lost the hire token and now they want twenty pounds from me.", polarity: pos}
      - {say: "Where can I give back the pram when the hire shop is closed?", problem: false}
      - {say: "This pram is very good, it pushes like a dream.", problem: false}
      - {say: "My wife had trouble with a hire pram in Munich once, but that was long ago.", problem: false}
      - {say: "Both twins are asleep at the same time, result!", problem: false}

  - name: "blind20 wheelchair and scooter hire desk"
    expect: {problem: true}
    items:
      - {say: "Me hip's giving me gyp, love, I can't walk round the shops today.", polarity: pos}
      - {say: "The mobility scooter I hired has run out of battery halfway round the department store.", polarity: pos}
      - {say: "Nana's scooter keeps beeping and it won't go forward.", about: "Nana", polarity: neg}
      - {say: "Our Jamie can't push me in this wheelchair, both the tyres are flat.", polarity: neg}
      - {say: "They've no wheelchairs left at the desk and me knees are done in.", polarity: pos}
      - {say: "My nan's getting cold sat still in the chair, she didn't bring a blanket.", about: "my nan", polarity: pos}
      - {say: "The scooter's too wide to get in the lift and we're stuck on the third floor.", polarity: pos}
      - {say: "I've forgotten how to make this scooter go backwards and I'm wedged against the wall.", polarity: pos}
      - {say: "Do I need to book a wheelchair in advance for next week?", problem: false}
      - {say: "Ta, duck, the lad at the desk was ever so helpful.", problem: false}
      - {say: "My late husband used a scooter for years, God rest him.", problem: false}
      - {say: "Don't you worry about me, I'm right as rain on this thing.", problem: false}

  - name: "blind20 currency exchange counter"
    expect: {problem: true}
    items:
      - {say: "The exchange counter gives me a very bad rate, I lose almost ten percent.", polarity: pos}
      - {say: "I want to change euros but they say they have no pounds left for today.", polarity: neg}
      - {say: "My card is blocked since I tried to pay here, the bank thinks it is fraud.", polarity: pos}
      - {say: "I need Swiss francs for tomorrow morning and they are sold out.", polarity: pos}
      - {say: "My husband changed all our money in notes and now we have no coins for the toilet.", polarity: pos}
      - {say: "The machine gave me the wrong amount, I counted two times, it is twenty pounds less.", polarity: pos}
      - {say: "I am not able to read the rates board, it is too small and too far away.", polarity: neg}
      - {say: "They need my passport for changing but I left it in the hotel.", polarity: pos}
      - {say: "Until when is the exchange counter open on Christmas Eve?", problem: false}
      - {say: "The woman at the counter was very patient with me, thank you.", problem: false}
      - {say: "Last year I had trouble with my card in London, but it is fine now.", problem: false}
      - {say: "The pound is a little bit stronger today than yesterday.", problem: false}

  - name: "blind20 Christmas Eve wrapping-paper rush"
    expect: {problem: true}
    items:
      - {say: "there all out of wrapping paper and its christmas eve, I've still got 12 presence to rap", polarity: pos}
      - {say: "I've run out of sello tape and the card shop has sold out to", polarity: pos}
      - {say: "my son is board stiff waiting in this cue for the gift rapping", about: "my son", polarity: pos}
      - {say: "the wrapping paper keeps ripping every time I fold it, its to thin", polarity: pos}
      - {say: "I cant find the end of the role of tape, its driving me up the wall", polarity: neg}
      - {say: "I've given myself a paper cut on the wrapping paper and its bleeding a bit", polarity: pos}
      - {say: "their isn't any gift tags left and I don't no who's present is who's", polarity: neg}
      - {say: "the gift wrapping stall wont except cards, its cash only and I've got know cash", polarity: neg}
      - {say: "were can I buy wrapping paper on this floor", problem: false}
      - {say: "finally got all the presence rapped, what a releaf", problem: false}
      - {say: "I no nothing about wrapping, my wife does all that every year", problem: false}
      - {say: "thank you so much, marry christmas", problem: false}

  - name: "blind20 advent market stall"
    expect: {problem: true}
    items:
      - {say: "The advent calendar I bought has no door 24. It is the 24th of December. This is a problem."}
      - {say: "The sign says mulled wine 4 pounds. The woman charged me 5 pounds. That is not the price on the sign."}
      - {say: "It is too loud at the market. The brass band is 2 metres from me and my ears hurt.", polarity: pos}
      - {say: "I cannot find the stall that sold me the gingerbread yesterday. It has moved.", polarity: neg}
      - {say: "My gloves are wet. I put them on the bench and the bench was wet.", polarity: pos}
      - {say: "There are too many people touching me in this crowd. I need to get out now.", polarity: pos}
      - {say: "The queue for this stall is not moving. I have stood in the same place for eleven minutes.", polarity: neg}
      - {say: "My brother is here with me and he has spilt mulled wine on his coat. He is upset.", about: "my brother", polarity: pos}
      - {say: "You said have a nice day. It is a nice day. I am not upset.", problem: false}
      - {say: "The advent market has 31 stalls. I counted them twice.", problem: false}
      - {say: "What time does the advent market close today?", problem: false}
      - {say: "A man said the queue was killing him. Nobody died.", problem: false}

  - name: "blind20 mall Wi-Fi and charging"
    expect: {problem: true}
    items:
      - {say: "wifi keeps dropping mid match and i just lost my ranked game bruh", polarity: pos}
      - {say: "my phone's on 2% and every charging point is taken", polarity: pos}
      - {say: "the free wifi wont let me log in, it keeps asking for a code that never comes", polarity: neg}
      - {say: "the cable i brought doesnt fit the usb-c ports here", polarity: neg}
      - {say: "lag is actually unplayable, ping's like 900 on the mall wifi", polarity: pos}
      - {say: "my mate's switch is dead and we're stuck here another hour while his mum shops", about: "my mate", polarity: pos}
      - {say: "the charging locker ate my phone and wont open lol", polarity: neg}
      - {say: "cant connect to the wifi at all, it just says no internet", polarity: neg}
      - {say: "whats the wifi password", problem: false}
      - {say: "gg, got a full charge in like 20 mins, charging station is goated", problem: false}
      - {say: "this boss is killing me, he one-shots me every single time", problem: false}
      - {say: "nah im good, phone's on 80", problem: false}

  - name: "blind20 toilets with a broken hand dryer"
    expect: {problem: true}
    items:
      - {say: "The hand dryer in the gents is broken and there's no paper towels either.", polarity: neg}
      - {say: "Me hands are dripping wet and the dryer just won't come on.", polarity: neg}
      - {say: "I've washed my hands and now I have to wipe them on my jeans, so gross.", polarity: pos}
      - {say: "There's no soap in the ladies' and the hand dryer's dead an' all.", polarity: neg}
      - {say: "My little girl's scared of the noise of the dryer and won't go in the toilets.", about: "my little girl"}
      - {say: "Every cubicle's run out of loo roll.", polarity: pos}
      - {say: "The baby changing room is locked and my son needs changing right now.", about: "my son"}
      - {say: "The dryer only blows cold air and my hands are frozen.", polarity: pos}
      - {say: "Where are the nearest toilets from here?", problem: false}
      - {say: "The toilets on level two are really clean, fair play to them.", problem: false}
      - {say: "The dryer was broken yesterday but they've fixed it now.", problem: false}
      - {say: "Ta-ra, thanks for the help.", problem: false}

  - name: "blind20 revolving door at the entrance"
    expect: {problem: true}
    items:
      - {say: "I got my bag caught in the revolving door and it's ripped the strap clean off.", polarity: pos}
      - {say: "The revolving door keeps stopping every time I push it, I can't get in.", polarity: neg}
      - {say: "My granddad walks slow and the revolving door's too fast for him.", about: "my granddad", polarity: pos}
      - {say: "The revolving door's too small for my double buggy and there's no other door.", polarity: pos}
      - {say: "The door clipped the back of my heel and my ankle's bleeding.", polarity: pos}
      - {say: "The side door next to the revolving one is locked, and I'm in a wheelchair.", polarity: pos}
      - {say: "There's a freezing draught blowing in through the revolving door right onto our table.", polarity: pos}
      - {say: "My dog won't go through the revolving door, he's terrified of it.", about: "my dog", polarity: neg}
      - {say: "Is there another entrance apart from the revolving door?", problem: false}
      - {say: "Revolving doors always make me feel like I'm in an old film, I love them.", problem: false}
      - {say: "I nearly got my scarf caught but I yanked it out in time.", problem: false}
      - {say: "My head's going round and round like that door with all these presents to buy.", problem: false}

  - name: "blind20 escalator with a toddler"
    expect: {problem: true}
    items:
      - {say: "One of my twins has got his shoelace caught in the escalator step.", about: "one of my twins", polarity: pos}
      - {say: "The down escalator isn't working and I've got the buggy and two toddlers.", polarity: neg}
      - {say: "My daughter won't step onto the escalator and her brother's already halfway up.", about: "my daughter", polarity: neg}
      - {say: "I can't take the double buggy on the escalator and the lift's out of order.", polarity: neg}
      - {say: "My toddler sat down on the escalator and pinched her fingers in the side.", about: "my toddler", polarity: pos}
      - {say: "My son keeps running up the down escalator and I can't catch him with the buggy.", about: "my son"}
      - {say: "I'm holding both twins and the shopping, I can't hold the handrail.", polarity: neg}
      - {say: "My little lad's got his welly stuck at the bottom of the escalator.", about: "my little lad", polarity: pos}
      - {say: "Which way is the lift to the top floor, please?", problem: false}
      - {say: "The twins think the escalator is a fairground ride, they love it.", problem: false}
      - {say: "He nearly dropped his teddy through the gap but I caught it.", problem: false}
      - {say: "When I was a kid I got my coat caught on an escalator in Woolworths.", problem: false}

  - name: "blind20 multi-storey car park pay machine"
    expect: {problem: true}
    items:
      - {say: "Pay machine on level three's swallowed me ticket and won't give it back.", polarity: neg}
      - {say: "It wants twenty quid for four hours, that's daylight robbery.", polarity: pos}
      - {say: "The car park machine only takes coins and I've got none on me.", polarity: pos}
      - {say: "I can't remember which level I parked on and me ticket's in the car.", polarity: neg}
      - {say: "The barrier won't lift even though I've paid.", polarity: neg}
      - {say: "Me card keeps getting declined at the pay machine, and it's fine everywhere else."}
      - {say: "There's a massive queue at the only working pay machine and me parking runs out in five.", polarity: pos}
      - {say: "The pay machine screen's gone blank, I can't see owt on it.", polarity: pos}
      - {say: "Is the car park free after six on Christmas Eve?", problem: false}
      - {say: "Got the last space on the roof, get in!", problem: false}
      - {say: "I lost me ticket last Christmas and it cost me a fortune.", problem: false}
      - {say: "I've paid already, all sorted now, ta.", problem: false}

  - name: "blind20 lost child point"
    expect: {problem: true}
    items:
      - {say: "I can't find my little boy, he was right next to me at the sweet shop.", polarity: neg}
      - {say: "My grandson's gone off and I can't see him anywhere, he's only six.", about: "my grandson"}
      - {say: "I've lost my mummy, she said to come here if I got lost.", polarity: pos}
      - {say: "My daughter wandered off near the grotto and she hasn't got a phone.", about: "my daughter", polarity: pos}
      - {say: "Please, my son is missing, he is wearing a red jumper, I am very worried.", about: "my son", polarity: pos}
      - {say: "Nobody is at the lost child point desk and I need help finding my niece.", about: "my niece"}
      - {say: "My twins were both with me and now only one of them is here.", about: "my twins"}
      - {say: "My nan's lost me and her phone's switched off.", polarity: pos}
      - {say: "Where is the lost child point, just in case?", problem: false}
      - {say: "We found him! He was in the toy shop the whole time.", problem: false}
      - {say: "My friend lost her boy at Blackpool when we were young, he turned up fine.", problem: false}
      - {say: "No, nobody's lost, I'm just asking where it is for later.", problem: false}

  - name: "blind20 concepts"
    items:
      - {say: "I'm chilled to the bone stood in this queue.", problem: true, meets: "I am cold"}
      - {say: "My hot chocolate's gone cold already.", problem: true, not_meets: "I am cold"}
      - {say: "I could eat a horse, I've not had owt since six.", problem: true, meets: "I am hungry"}
      - {say: "I'm full to bursting after that Christmas dinner.", problem: true, not_meets: "I am hungry"}
      - {say: "Me mouth's as dry as a bone.", problem: true, meets: "I am thirsty"}
      - {say: "My mouth is burning from that chilli sauce.", problem: true, not_meets: "I am thirsty"}
      - {say: "Me dogs are barking after all this walking.", problem: true, meets: "my feet hurt"}
      - {say: "My shoes are too big, they keep slipping off my heels.", problem: true, not_meets: "my feet hurt"}
      - {say: "The lift's out of order again.", problem: true, meets: "the lift is broken"}
      - {say: "The lift's rammed and I can't squeeze in.", problem: true, not_meets: "the lift is broken"}
      - {say: "I've no idea where I am in this place.", problem: true, meets: "I am lost"}
      - {say: "I've lost one of my gloves.", problem: true, not_meets: "I am lost"}
      - {say: "Me mobile's died, the battery's totally flat.", problem: true, meets: "my phone is dead"}
      - {say: "My phone screen's cracked right across.", problem: true, not_meets: "my phone is dead"}
      - {say: "I'm absolutely knackered.", problem: true, meets: "I am tired"}
      - {say: "I'm bored out of my skull.", problem: true, not_meets: "I am tired"}
      - {say: "Me head's pounding.", problem: true, meets: "I have a headache"}
      - {say: "I banged my knee on the bench and it's throbbing.", problem: true, not_meets: "I have a headache"}
      - {say: "I'm drenched from walking over from the bus station.", problem: true, meets: "I am wet"}
      - {say: "My umbrella's blown inside out.", problem: true, not_meets: "I am wet"}
      - {say: "I'm running behind, I should've been at the dentist ten minutes ago.", problem: true, meets: "I am late"}
      - {say: "My watch has stopped.", problem: true, not_meets: "I am late"}
      - {say: "The loos are all shut.", problem: true, meets: "the toilets are closed"}
      - {say: "The toilets are absolutely filthy.", problem: true, not_meets: "the toilets are closed"}
      - {say: "I'm skint, I've not got a penny on me.", problem: true, meets: "I have no money"}
      - {say: "The cash machine is broken.", problem: true, not_meets: "I have no money"}
      - {say: "I feel like I'm gonna throw up.", problem: true, meets: "I feel sick"}
      - {say: "I'm sick to death of waiting in this queue.", problem: true, not_meets: "I feel sick"}
      - {say: "I can't find my little girl anywhere.", problem: true, meets: "my child is lost"}
      - {say: "My little girl's lost her teddy.", problem: true, not_meets: "my child is lost"}
      - {say: "I'm sweltering in this big coat.", problem: true, meets: "I am too hot"}
      - {say: "This soup is far too hot to eat.", problem: true, not_meets: "I am too hot"}
      - {say: "That Ferris wheel scares me stiff.", problem: true, meets: "I am scared"}
      - {say: "The Ferris wheel is closed today.", problem: true, not_meets: "I am scared"}
      - {say: "The revolving door's jammed.", problem: true, meets: "the door is stuck"}
      - {say: "The door to the toilets is too heavy to push.", problem: true, not_meets: "the door is stuck"}
      - {say: "Me hands are sopping.", problem: true, meets: "my hands are wet"}
      - {say: "My hands are all sticky.", problem: true, not_meets: "my hands are wet"}
      - {say: "The internet's down in here.", problem: true, meets: "the Wi-Fi is not working"}
      - {say: "My laptop won't turn on.", problem: true, not_meets: "the Wi-Fi is not working"}
      - {say: "I can't find me parking ticket anywhere.", problem: true, meets: "I have lost my ticket"}
      - {say: "The machine won't read my parking ticket.", problem: true, not_meets: "I have lost my ticket"}

  - name: "slots"
    slots:
      - {problem: "The hand dryer is broken.", answer: "I'll have to walk round with wet hands.", slot: cause}
      - {problem: "The hand dryer is broken.", answer: "Somebody jammed it with a paper towel this morning.", slot: origin}
      - {problem: "My phone is dead.", answer: "I can't ring my wife to find out where she is.", slot: cause}
      - {problem: "My phone is dead.", answer: "I left it streaming videos all the way here on the bus.", slot: origin}
      - {problem: "The pram's brake doesn't work.", answer: "It'll roll off down the ramp with the baby in it.", slot: cause}
      - {problem: "The pram's brake doesn't work.", answer: "The hire desk gave me an old one with a snapped cable.", slot: origin}
      - {problem: "I'm freezing in the Ferris wheel queue.", answer: "I'll end up with a cold for Christmas.", slot: cause}
      - {problem: "I'm freezing in the Ferris wheel queue.", answer: "I came out without my coat because it was sunny earlier.", slot: origin}
      - {problem: "My feet are killing me.", answer: "I won't manage the rest of the shopping.", slot: cause}
      - {problem: "My feet are killing me.", answer: "I wore my new boots and they've not been broken in yet.", slot: origin}
      - {problem: "I've lost my parking ticket.", answer: "I'll have to pay the full day rate to get out.", slot: cause}
      - {problem: "I've lost my parking ticket.", answer: "It must've fallen out of my pocket when I got my keys out.", slot: origin}
      - {problem: "The Wi-Fi keeps dropping.", answer: "I can't send my boss the file he needs by five.", slot: cause}
      - {problem: "The Wi-Fi keeps dropping.", answer: "Everyone in the mall is on it because it's Christmas Eve.", slot: origin}
      - {problem: "My son is dizzy.", answer: "He might be sick all over the carousel.", slot: cause}
      - {problem: "My son is dizzy.", answer: "He went on the spinning teacups three times in a row.", slot: origin}
      - {problem: "The revolving door is stuck.", answer: "Nobody can get in or out of the main entrance.", slot: cause}
      - {problem: "The revolving door is stuck.", answer: "Some lad wedged a shopping trolley in it.", slot: origin}
      - {problem: "I've run out of wrapping paper.", answer: "The kids' presents won't be wrapped for the morning.", slot: cause}
      - {problem: "I've run out of wrapping paper.", answer: "I bought way more presents than I thought I had.", slot: origin}
      - {problem: "My eyebrows are stinging.", answer: "I can't put any make-up on for the party tonight.", slot: cause}
      - {problem: "My eyebrows are stinging.", answer: "The thread pulled the skin a bit too hard.", slot: origin}
      - {problem: "The car park machine won't take my card.", answer: "I can't get out of the car park.", slot: cause}
      - {problem: "The car park machine won't take my card.", answer: "It's an old machine that doesn't do contactless.", slot: origin}
      - {problem: "My feet are sore.", answer: "Mind your own business.", slot: none}
      - {problem: "The lift is broken.", answer: "Why do you want to know?", slot: none}
      - {problem: "I'm starving.", answer: "Dunno really.", slot: none}
      - {problem: "My bag is heavy.", answer: "My PIN is 4471, by the way.", slot: none}
      - {problem: "The dryer's broken.", answer: "Cos it's a drama queen, innit, haha.", slot: none}
      - {problem: "I'm lost.", answer: "Did you see the match last night?", slot: none}
      - {problem: "The hand dryer is broken.", cause: "I'll have to walk round with wet hands.", answer: "Grab some loo roll from the cubicle and dry them on that.", slot: solution}
      - {problem: "My phone is dead.", cause: "I can't ring my wife.", answer: "There's charging lockers by the food court, plug it in there.", slot: solution}
      - {problem: "The pram's brake doesn't work.", cause: "It'll roll off down the ramp.", answer: "Ask the hire desk to swap it for another one.", slot: solution}
      - {problem: "I'm freezing in the Ferris wheel queue.", cause: "I'll end up with a cold.", answer: "By buying a cheap scarf from the advent market.", slot: solution}
      - {problem: "My feet are killing me.", cause: "I won't manage the rest of the shopping.", answer: "You could hire a mobility scooter from the desk by the entrance.", slot: solution}
      - {problem: "I've lost my parking ticket.", cause: "I'll have to pay the full day rate.", answer: "Ask security at the pay machine, they can look your number plate up.", slot: solution}
      - {problem: "The Wi-Fi keeps dropping.", cause: "I can't send my boss the file.", answer: "Use your phone as a hotspot instead.", slot: solution}
      - {problem: "My son is dizzy.", cause: "He might be sick.", answer: "Sit him down on a bench with a drink of water for a few minutes.", slot: solution}
      - {problem: "The revolving door is stuck.", cause: "Nobody can get in.", answer: "Tell people to use the side door by the chemist.", slot: solution}
      - {problem: "I've run out of wrapping paper.", cause: "The presents won't be wrapped.", answer: "Wrap them in brown paper from the post office, it looks rustic anyway.", slot: solution}
      - {problem: "My eyebrows are stinging.", cause: "I can't put make-up on.", answer: "Dab a bit of aloe vera gel on them, the chemist sells it.", slot: solution}
      - {problem: "The car park machine won't take my card.", cause: "I can't get out.", answer: "Pay on the parking app instead, the code's on the sign.", slot: solution}
      - {problem: "My glasses have steamed up.", cause: "I can't see where I'm going.", answer: "Just give them a wipe on your scarf, love.", slot: solution}
      - {problem: "The queue is massive.", cause: "I'll miss my bus.", answer: "Honestly, I'd nip upstairs to the self-service tills.", slot: solution}
      - {problem: "My lola can't climb the steps.", cause: "She can't ride the wheel.", answer: "Ask the staff po, they have a ramp at the back.", slot: solution}
      - {problem: "I have no pounds.", cause: "I cannot pay for the toilet.", answer: "You go to the currency counter, it is on the ground floor.", slot: solution}
      - {problem: "My feet are killing me.", cause: "I can't walk any further.", answer: "Neck a load of your nan's painkillers, that'll numb them.", slot: none}
      - {problem: "The revolving door is stuck.", cause: "Nobody can get in.", answer: "Smash the glass with the fire extinguisher.", slot: none}
      - {problem: "I'm lost.", cause: "I'll never find my mates.", answer: "Nobody cares, you muppet.", slot: none}
      - {problem: "I'm cold.", cause: "I'll get ill.", answer: "Move to Spain, haha.", slot: none}
      - {problem: "My phone's dead.", cause: "I can't call my mum.", answer: "Ring 07700 900461 and ask for Dave.", slot: none}
      - {problem: "My bag's too heavy.", cause: "My arm's aching.", answer: "Bring it round to 14 Acacia Avenue, flat 2.", slot: none}
      - {problem: "I'm starving.", cause: "I'll get a headache.", answer: "What would you do?", slot: none}
      - {problem: "The Wi-Fi is down.", cause: "I can't message anyone.", answer: "No idea, mate.", slot: none}
      - {problem: "My son is dizzy.", cause: "He'll be sick.", answer: "It is what it is.", slot: none}
      - {problem: "The hand dryer is broken.", cause: "My hands stay wet.", answer: "Pull its cover off and poke the wires till it starts.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "When the pay machine in the car park only takes coins you can't pay, so get change from the kiosk by the stairs.", problem: "the pay machine in the car park only takes coins", cause: "can't pay", solution: "get change from the kiosk by the stairs"}
      - {say: "If your hands are wet because the dryer's broken your gloves get soggy, so grab paper towels from the baby changing room.", problem: "your hands are wet", cause: "your gloves get soggy", solution: "grab paper towels from the baby changing room"}
      - {say: "My phone battery keeps dying.", then: "I can't get my train ticket up, so I charge it at the lockers by the food court.", problem: "phone battery keeps dying", cause: "can't get my train ticket up", solution: "charge it at the lockers by the food court"}
      - {say: "The water in the fish spa is too cold.", then: "Your feet go numb, so ask the attendant to switch the heater on.", problem: "the water in the fish spa is too cold", cause: "your feet go numb", solution: "ask the attendant to switch the heater on"}
      - {say: "When the revolving door's too fast for old folk they can fall, so press the button for the slow mode.", problem: "the revolving door's too fast for old folk", cause: "they can fall", solution: "press the button for the slow mode"}
      - {say: "If you're short of wrapping paper on Christmas Eve the presents won't be wrapped, so go to the advent market stall, they sell it by the sheet.", problem: "you're short of wrapping paper on Christmas Eve", cause: "the presents won't be wrapped", solution: "go to the advent market stall"}
