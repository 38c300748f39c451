# Language set blind32
# Written 2026-12-25, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md; no code, data, tests, other evaluation sets,
# READMEs or git history were read, no search tools were used and the system was not run.
# Every utterance was written fresh for this set, as people talk in a mall on Christmas Day
# evening (the mall is open late); no word list was used.
#
# Settings: board game café, comic and manga shop, tropical fish and aquarium shop, hardware and
#   DIY store, car rental desk, e-scooter hire bay outside the mall, pop-up art gallery, baby and
#   family photo studio, vending machine corridor, supermarket self-checkout tills, jigsaw and
#   puzzle shop, the footbridge to the train station, kebab shop, mobile phone repair stall, mall
#   security office, greengrocer, bubble tea shop, cobbler and shoe repair (all 18).
# Speakers: Maltese, Basque, Georgian, Armenian, Uzbek, Burmese, Khmer, Yoruba, Hausa, Zulu,
#   Haitian Creole and Québécois speakers or learners of English; a Hull docker, a Sunderland
#   nurse (Mackem), a Dundee grandmother, a Cork hurler, a Hawaiian surfer in pidgin, a Pittsburgh
#   steelworker ("yinz"); a sleep-deprived new dad with a baby, a London teenager in
#   multicultural slang, an over-polite retired headteacher, a woman with aphasia who speaks in
#   short broken phrases, a man slightly tipsy after the office party, a builder who swears
#   mildly, a ten-year-old typing on their mum's phone.
#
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
#   meets = a plain concept the utterance's problem is an instance of; not_meets = a near miss it must not be taken for.
#   slots: answer to "Why is that a problem?" (no cause given): cause = consequence, origin = where it
#          came from, none = refusal/joke/insult/private info/unrelated/dunno/question. With a cause
#          given, the answer to "How can it be solved?": solution = a fix, none = as above (and
#          harmful "fixes").
#   lessons: one sentence (or two turns with `then`) teaching a whole problem/cause/solution.

sections:
  - name: "blind32 board game café"
    expect: {problem: true}
    items:
      - {say: "Tabarnak, we wait forty minute already and nobody bring us the game we ask for", polarity: neg}
      - {say: "our table is proper wobbly, all the little wooden sheep keep sliding off the board", polarity: pos}
      - {say: "Ah lads, me da's after spilling his hot chocolate all over the Monopoly money", about: "me da", polarity: pos}
      - {say: "the catan box is missing half the wheat cards so we cant even play it right", polarity: neg}
      - {say: "I'm so terribly sorry to trouble you, but my grandson here can't reach the shelf with the children's games on it.", about: "my grandson", polarity: neg}
      - {say: "Ho brah, dis café so loud, I no can hear my friends explain da rules", polarity: neg}
      - {say: "Sorry, the café lady say no table free for us until nine o clock, and we have two small kids", polarity: neg}
      - {say: "bruv my hands are bare sticky from the nachos and now the cards are all stuck together", polarity: pos}
      - {say: "Them lights over our corner keep flickerin' n'at, and it's givin' my wife here a migraine", about: "my wife", polarity: pos}
      - {say: "We cannot find instruction in English for this game, only German and Dutch, nobody of us read it", polarity: neg}
      - {say: "Is this board game place open late tonight, being Christmas and that?", problem: false}
      - {say: "We WON!! first time ever i beat my sister at ticket to ride", problem: false}
      - {say: "The rules were a total nightmare last year but the staff lad explained it and now we're sorted", problem: false}
      - {say: "Oh this game is murder, honestly, I love it, one more round", problem: false}

  - name: "blind32 comic and manga shop"
    expect: {problem: true}
    items:
      - {say: "nah the new One Piece volume is sold out already, thats actually peak innit"}
      - {say: "My son here cant find the Pokémon cards anywhere and hes about to cry", about: "my son", polarity: neg}
      - {say: "The plastic on this manga is torn and the cover's all creased, and it's meant to be a present", polarity: pos}
      - {say: "Excuse me, I want buy comic for my nephew but I don't know which one is okay for ten years old", polarity: neg}
      - {say: "ugh the card thing at the comic shop keeps saying DECLINED and I know there's money on it", polarity: neg}
      - {say: "i dropped my bag and my new goku figures arm snaped off", polarity: pos}
      - {say: "It's that packed in here I cannae get near the shelves, son", polarity: neg}
      - {say: "Eeh, my daughter's been queuin' an hour for the signin' and she's gone all faint, pet", about: "my daughter", polarity: pos}
      - {say: "I bought volume three twice by mistake and they say no refunds over Christmas", polarity: neg}
      - {say: "the sticker on the shelf says twelve quid but the till charged me eighteen", polarity: pos}
      - {say: "Do yinz got them old Batman ones from the eighties?", problem: false}
      - {say: "My little brother back in Tashkent collect these, he would love this shop", problem: false}
      - {say: "It was sold out this morning but they restocked, I got the last one!!", problem: false}
      - {say: "This comic is killing me, I'm crying laughing at the cat bit", problem: false}
      - {say: "Cheers, that's all I was after, ta-ra", problem: false}

  - name: "blind32 tropical fish and aquarium shop"
    expect: {problem: true}
    items:
      - {say: "The bag wi' my neon tetras is going cold and it's an hour's drive home", polarity: pos}
      - {say: "my daughter's new goldfish is floating on its side in the bag and she's in bits", about: "my daughter", polarity: pos}
      - {say: "The man say I can't buy the clownfish until I bring a test of my water", polarity: neg}
      - {say: "Ho, dis bag stay leakin', water all ovah my slippahs", polarity: pos}
      - {say: "I need a new filter sponge for the tank but I haven't a clue which size fits", polarity: neg}
      - {say: "The shop have no more frozen bloodworm and my fish only eat this one", polarity: neg}
      - {say: "the big sack of aquarium gravel has split open all over the car park", polarity: pos}
      - {say: "i cant remember what food the shop man said for my axolotl and mum is waiting in the car", polarity: neg}
      - {say: "This tank light I bought yesterday keeps flickering on and off like a disco", polarity: pos}
      - {say: "What temperature should I keep a betta tank at?", problem: false}
      - {say: "All six of our fish survived the move, I'm made up", problem: false}
      - {say: "My cousin in Cap-Haïtien, his aquarium always dirty, but he is far from here", problem: false}
      - {say: "Nothing wrong with the fish, I just come to look at the big shark tank with the kids", problem: false}

  - name: "blind32 hardware and DIY store"
    expect: {problem: true}
    items:
      - {say: "The tin of paint they mixed me is way lighter than the colour on the little card", polarity: pos}
      - {say: "For flip's sake, these screws are too bloody long for the hinge", polarity: pos}
      - {say: "I can't find wall plugs for plasterboard anywhere in this aisle", polarity: neg}
      - {say: "The ladder'll no fit in ma wee car, hen", polarity: neg}
      - {say: "Oh no, my husband has cut his thumb on the knife display, it's bleeding", about: "my husband", polarity: pos}
      - {say: "The key cutting machine's out of order and I need a spare key for the lodger tonight", polarity: neg}
      - {say: "Excuse, I need drill bit for concrete wall but all box is empty", polarity: neg}
      - {say: "my hands are covered in wood stain and it won't wash off for nothing", polarity: neg}
      - {say: "this trolley has one crazy wheel, it always pull me to the left into the shelves", polarity: pos}
      - {say: "I've only gone and bought the wrong size bulb, and the landing's pitch black at home", polarity: pos}
      - {say: "Where would I find sandpaper, please?", problem: false}
      - {say: "Flat-pack wardrobe's finally built and only one screw left over, get in!", problem: false}
      - {say: "The shelf fell down last week but my neighbour put it back up, solid now", problem: false}
      - {say: "My brother in Bilbao is painter, he always complain about his ladder, ha", problem: false}

  - name: "blind32 car rental desk"
    expect: {problem: true}
    items:
      - {say: "The lady at the desk say they have no record of my booking, nothing", polarity: neg}
      - {say: "They want seventy pound extra because my licence is from Armenia", polarity: pos}
      - {say: "This queue for the car hire hasn't moved in half an hour", polarity: neg}
      - {say: "the baby seat they gave us is too small, it won't click in", polarity: neg}
      - {say: "I've lost the confirmation email and they won't serve me without it", polarity: neg}
      - {say: "Car they give us stinks of smoke and my wife's got asthma, she's coughing already", about: "my wife", polarity: pos}
      - {say: "Wah, da rental desk stay pau already and I need da keys fo' early tomorrow"}
      - {say: "They give me manual car but I only know drive automatic", polarity: neg}
      - {say: "My licence expired two days ago and they refuse to give me the car, what I do", polarity: neg}
      - {say: "Do you know is the car rental open tomorrow on Boxing Day?", problem: false}
      - {say: "We got upgraded to a big SUV for free, class!", problem: false}
      - {say: "Last time I hired from here the car had a flat, but sure this one's grand", problem: false}
      - {say: "This car hire place is a zoo tonight haha, but we are fine, we have our keys", problem: false}

  - name: "blind32 e-scooter hire bay"
    expect: {problem: true}
    items:
      - {say: "the app wont unlock the scooter it just keeps spinning and spinning", polarity: neg}
      - {say: "All the scooters in the bay are gone, not even one left", polarity: neg}
      - {say: "I park the scooter already but it still charging me money every minute", polarity: pos}
      - {say: "The brakes on this one are squealing and they barely stop it", polarity: neg}
      - {say: "My girlfriend's scooter cut out in the middle of the bay and now it won't start", about: "my girlfriend", polarity: neg}
      - {say: "It's chuckin' it down and the scooter seat's sopping, I'm wet through", polarity: pos}
      - {say: "The helmet from the box is too small for my head, it pinch", polarity: pos}
      - {say: "Ho, da handlebar stay all loose, brah, da ting wobble like crazy", polarity: pos}
      - {say: "The kickstand's broke and the flippin' scooter keeps falling over onto me foot", polarity: pos}
      - {say: "How much is it per minute for these scooters?", problem: false}
      - {say: "Scooted here from the flat in five minutes, dead easy", problem: false}
      - {say: "Mine died halfway home yesterday but today it's fully charged, no bother", problem: false}
      - {say: "Nah, nothing wrong with the scooter, I'm just waiting on me mate", problem: false}

  - name: "blind32 pop-up art gallery"
    expect: {problem: true}
    items:
      - {say: "I cannot see the paintings at all, too many people standing in front", polarity: neg}
      - {say: "The light in the back room is so dim I can't read the little cards next to the pictures", polarity: neg}
      - {say: "Do forgive me, but my husband has been standing for an hour and his knee is giving him terrible trouble.", about: "my husband", polarity: pos}
      - {say: "I want to buy this small painting but they take only cash and I have no cash", polarity: neg}
      - {say: "my son touched the sculpture and a bit fell off and now they want us to pay for it", polarity: pos}
      - {say: "Is very strong smell of paint here, it make me dizzy", polarity: pos}
      - {say: "The audio guide headphones are crackling, I can't hear a word", polarity: neg}
      - {say: "Nobody at the desk and I need a receipt for the print I just bought", polarity: neg}
      - {say: "It's roastin' in here, I've me coat over me arm and I'm sweatin' buckets", polarity: pos}
      - {say: "Who painted the big blue one by the door?", problem: false}
      - {say: "This painting is so beautiful, it make me cry a little", problem: false}
      - {say: "The artist is my friend, he was so nervous for tonight but it went really well", problem: false}
      - {say: "That one's a right disaster, ha, on purpose mind, it's called Disaster Number Four", problem: false}

  - name: "blind32 baby and family photo studio"
    expect: {problem: true}
    items:
      - {say: "She won't stop crying, we can't get one single photo of her, I've had about two hours sleep", polarity: neg}
      - {say: "Our slot was at seven and they still haven't called us in", polarity: neg}
      - {say: "My son don't want to smile, he only make faces at the camera", polarity: neg}
      - {say: "we forgot the baby's christmas jumper, it's on the radiator at home", polarity: pos}
      - {say: "Sorry, sorry, the baby's done a poo all over the white backdrop", polarity: pos}
      - {say: "They want fifty pound for each photo, is too much for us", polarity: pos}
      - {say: "Me mam's in her wheelchair and she can't get up the step into the studio, like", about: "me mam", polarity: neg}
      - {say: "The lights are too bright, my daughter's eyes are all watering", about: "my daughter", polarity: pos}
      - {say: "my little sister keeps pulling my hair in every picture and mum just laughs", polarity: pos}
      - {say: "How long until the prints are ready?", problem: false}
      - {say: "The photos came out lovely, even the dog sat still for once", problem: false}
      - {say: "She was fussing earlier but she's fast asleep now, bless her", problem: false}
      - {say: "My grandmother in Kano, she never liked photos, she always hide her face", problem: false}
      - {say: "Thank you, the photographer was very patient with us", problem: false}

  - name: "blind32 vending machine corridor"
    expect: {problem: true}
    items:
      - {say: "This machine took my two euro... sorry, my two pound, and nothing came out", polarity: neg}
      - {say: "My crisps are stuck on the spiral thing, just hanging there", polarity: pos}
      - {say: "The card reader on the coffee machine is blinking red and won't take my card", polarity: neg}
      - {say: "Me mate's can of pop's exploded all over his shirt", about: "me mate", polarity: pos}
      - {say: "No change machine down here and I only got a twenty", polarity: neg}
      - {say: "The water button is not working, all the others work fine", polarity: neg}
      - {say: "This corridor's that dark I can't read the prices", polarity: neg}
      - {say: "Hic... chocolate machine gave me a Bounty, I wanted a Twix, I hate Bounty", polarity: pos}
      - {say: "The coffee come out cold and taste like plastic", polarity: pos}
      - {say: "Is there a machine that sells phone chargers down here?", problem: false}
      - {say: "Got two cans for the price of one, machine's broken in the best way", problem: false}
      - {say: "It ate my coin yesterday but the security lady gave it me back", problem: false}
      - {say: "Honestly nothing's wrong, I'm just having a sit down away from the noise", problem: false}

  - name: "blind32 supermarket self-checkout tills"
    expect: {problem: true}
    items:
      - {say: "It keeps saying unexpected item in the bagging area, there's nothing there!", polarity: pos}
      - {say: "The till won't scan the barcode on my turkey crown", polarity: neg}
      - {say: "It needs someone to check my age for the wine and nobody's coming", polarity: neg}
      - {say: "The machine gave me no change, it just swallowed my tenner", polarity: neg}
      - {say: "bruv the self checkout froze halfway and ive scanned like twenty things already", polarity: pos}
      - {say: "Excuse me, it say weigh carrot but I cannot find carrot on the screen", polarity: neg}
      - {say: "My wife's struggling here, the handle's snapped off her bag-for-life", about: "my wife", polarity: pos}
      - {say: "I scanned the sprouts twice and now I've paid double for them", polarity: pos}
      - {say: "Card... no. Machine say no. Pay... can't.", polarity: neg}
      - {say: "All the self-checkouts are shut bar one and the queue's round the crisps aisle", polarity: pos}
      - {say: "Which till takes cash?", problem: false}
      - {say: "First time using one of these and it worked first go, nice", problem: false}
      - {say: "It was shouting at me about the bag but the lady sorted it, I'm all paid", problem: false}
      - {say: "These machines'll be the death of me, ha, but I'm alright", problem: false}

  - name: "blind32 jigsaw and puzzle shop"
    expect: {problem: true}
    items:
      - {say: "There's a piece missing from the puzzle we bought here last week"}
      - {say: "The box is all squashed and the pieces keep falling out the corner", polarity: pos}
      - {say: "My grandson here wants the 3D castle but it's far too hard for him, he's getting upset", about: "my grandson", polarity: pos}
      - {say: "I can't find a puzzle mat big enough for the two thousand piece", polarity: neg}
      - {say: "my puzzle slid off the tray in the car park and now its all in bits again", polarity: pos}
      - {say: "Is too expensive, forty pound for cardboard, I have not enough money", polarity: neg}
      - {say: "I'm stuck on this wooden puzzle box thing, I can't get it open", polarity: neg}
      - {say: "Me nan's glasses are broke and she can't see the tiny pieces", about: "me nan", polarity: neg}
      - {say: "Aupa, the picture on the box is a different colour to the one inside, it's a misprint", polarity: pos}
      - {say: "Do you sell the ones with the Eiffel Tower on?", problem: false}
      - {say: "We finished the thousand piece one in two days, proper chuffed", problem: false}
      - {say: "The missing piece turned up under the dog's bed, panic over", problem: false}
      - {say: "Life's a puzzle, eh? Ha. Anyway I'm only browsing", problem: false}

  - name: "blind32 footbridge to the train station"
    expect: {problem: true}
    items:
      - {say: "The footbridge is like an ice rink tonight", polarity: pos}
      - {say: "Lift. Bridge. No... not go. Stairs... can't.", polarity: neg}
      - {say: "My dad can't manage the steps up to the bridge with his bad hip", about: "my dad", polarity: neg}
      - {say: "It's blowing a gale on the bridge and me brolly's turned inside out", polarity: pos}
      - {say: "The lights on the bridge are off, it's pitch black up there", polarity: neg}
      - {say: "There's a crowd blocking the bridge and my train goes in four minutes", polarity: pos}
      - {say: "which way is platform 3 i cant see any signs on this bridge", polarity: neg}
      - {say: "The bridge shake a lot when people walk, I am scared of high", polarity: pos}
      - {say: "The wheel's come off me suitcase halfway across the bridge", polarity: pos}
      - {say: "Is this the bridge for the train station?", problem: false}
      - {say: "Made it over the bridge just in time, the train's still sat there", problem: false}
      - {say: "The bridge was closed this morning but it's open again now", problem: false}
      - {say: "Going back for the hats would be a bridge too far, ha, we'll buy new ones", problem: false}

  - name: "blind32 kebab shop"
    expect: {problem: true}
    items:
      - {say: "My kebab is dripping garlic sauce all down me coat", polarity: pos}
      - {say: "They've given us chicken and I definitely said lamb", polarity: pos}
      - {say: "There's chilli in it and my son can't handle spicy, he's gone bright red", about: "my son", polarity: neg}
      - {say: "Queue's out the door and I've ten minutes till me bus", polarity: pos}
      - {say: "Chips. Cold. Not... not hot."}
      - {say: "They forgot my garlic bread and I'm already halfway to the car", polarity: pos}
      - {say: "Hic, I've dropped half me doner on the floor, the good half", polarity: pos}
      - {say: "I'm vegetarian and they put meat in my falafel wrap!", polarity: pos}
      - {say: "No napkins left and my fingers all covered with sauce", polarity: neg}
      - {say: "The card machine at the kebab place isn't working and I've got no cash on me", polarity: neg}
      - {say: "Does this kebab shop do halal?", problem: false}
      - {say: "Best kebab I've ever had, no word of a lie", problem: false}
      - {say: "The kids were starving before but they've eaten the lot now", problem: false}
      - {say: "My mate got food poisoning here on his stag do, years back", problem: false}

  - name: "blind32 mobile phone repair stall"
    expect: {problem: true}
    items:
      - {say: "My phone screen's cracked right across, you can barely see the time", polarity: pos}
      - {say: "the charging port is loose, it only charges if i hold it at a funny angle", polarity: pos}
      - {say: "They say three hours to fix and they close at nine", polarity: pos}
      - {say: "I drop my phone in the toilet and now it won't turn on", polarity: neg}
      - {say: "My daughter's phone keeps restarting on its own, she's fuming", about: "my daughter", polarity: pos}
      - {say: "The speaker is crackling so bad I can't hear nobody on calls", polarity: neg}
      - {say: "The repair man say they have no parts for my model", polarity: neg}
      - {say: "my tablets screen has gone all stripy and i was in the midle of my game", polarity: pos}
      - {say: "The camera lens has gone all cloudy inside, every picture is foggy", polarity: pos}
      - {say: "How much to change a battery on an iPhone 12?", problem: false}
      - {say: "They fixed it in twenty minutes, works like new", problem: false}
      - {say: "My old phone got smashed last year but I've a new one now", problem: false}
      - {say: "Nothing's wrong with my phone, I'm just collecting it for my sister", problem: false}

  - name: "blind32 mall security office"
    expect: {problem: true}
    items:
      - {say: "I turn around and my boy is gone, he is six, red coat, please help", polarity: pos}
      - {say: "Someone's nicked my handbag off the back of my chair in the food court", polarity: pos}
      - {say: "I've lost my car in the multi-storey, I can't remember what level", polarity: neg}
      - {say: "The security office is locked and there's nobody here to help", polarity: neg}
      - {say: "A man keeps following me and my friend round the shops, it's creepy", polarity: pos}
      - {say: "My wallet's fell out somewhere between Boots and the food court", polarity: pos}
      - {say: "The fire door alarm keeps going off and my son is terrified", about: "my son", polarity: pos}
      - {say: "My granny here's lost her hearing aid somewhere in the mall", about: "my granny", polarity: pos}
      - {say: "Bag... bench. One minute. Gone. Bags gone.", polarity: pos}
      - {say: "Where's the lost property, please?", problem: false}
      - {say: "They found my bag, everything still in it, thank God", problem: false}
      - {say: "My aunt had her purse stolen in Paris, oh, years ago now", problem: false}
      - {say: "Thank you, officer, have a lovely Christmas", problem: false}

  - name: "blind32 greengrocer"
    expect: {problem: true}
    items:
      - {say: "These avocados are rock hard, every one of them", polarity: pos}
      - {say: "The strawberries I bought are mouldy on the bottom", polarity: pos}
      - {say: "Paper bag's split and me oranges are rolling all over the floor", polarity: pos}
      - {say: "They have no fresh coriander and I need it for the plov tonight", polarity: neg}
      - {say: "My wife is allergic to kiwi and they put one in the fruit box", about: "my wife", polarity: pos}
      - {say: "The scales aren't working so they can't weigh my spuds", polarity: neg}
      - {say: "Bananas all green, they won't be ready for days", polarity: neg}
      - {say: "This box of clementines is too heavy to carry to the bus, my arms are dropping off", polarity: pos}
      - {say: "The lettuce has gone all slimy at the bottom", polarity: pos}
      - {say: "Are these mangoes from Pakistan?", problem: false}
      - {say: "These cherries are lush, best I've had all year", problem: false}
      - {say: "The sprouts were sold out but he found a bag out the back for me", problem: false}
      - {say: "My mother back in Ibadan sells tomatoes at the market, she does very well", problem: false}

  - name: "blind32 bubble tea shop"
    expect: {problem: true}
    items:
      - {say: "The pearls keep getting stuck in my straw", polarity: pos}
      - {say: "The straw won't go through the lid, it just bends", polarity: neg}
      - {say: "ugh they put milk in mine and I'm lactose intolerant", polarity: pos}
      - {say: "My drink is way too sweet, I asked for thirty percent", polarity: pos}
      - {say: "The cup is leaking out the bottom onto my jeans", polarity: pos}
      - {say: "My sister here got jelly instead of pearls and she hates jelly", about: "my sister", polarity: pos}
      - {say: "They only take card and my card keep saying declined", polarity: neg}
      - {say: "The ice has all melted and now it tastes watery", polarity: pos}
      - {say: "The order screen is only in Chinese, I can't read anything", polarity: neg}
      - {say: "What's the brown sugar one like?", problem: false}
      - {say: "This taro one is unreal, I'm obsessed", problem: false}
      - {say: "I spilled it earlier but they made me a new one for free", problem: false}
      - {say: "No dramas, mine's perfect", problem: false}

  - name: "blind32 cobbler and shoe repair"
    expect: {problem: true}
    items:
      - {say: "Shoe... heel. Off. Gone.", polarity: pos}
      - {say: "The zip on me boot's stuck halfway up", polarity: pos}
      - {say: "My shoes are letting water in through the sole", polarity: pos}
      - {say: "The cobbler says they won't be ready until after New Year", polarity: neg}
      - {say: "My husband's lace has snapped and he can't tie his shoe", about: "my husband", polarity: neg}
      - {say: "These new shoes are rubbing my heel raw", polarity: pos}
      - {say: "The cobbler lost my ticket and now he can't find my boots", polarity: neg}
      - {say: "There's a nail poking up through the insole into my foot", polarity: pos}
      - {say: "My key ring just broke and all the keys fell down the drain grate", polarity: pos}
      - {say: "Can you get keys cut at the cobbler's?", problem: false}
      - {say: "He fixed my granddad's old brogues, good as new", problem: false}
      - {say: "My boots were leaking but I've had them resoled, dry as a bone now", problem: false}
      - {say: "These shoes have walked a thousand miles, figuratively speaking, and they're still fine", problem: false}

  - name: "blind32 concepts"
    items:
      - {say: "Ah'm chitterin', it's pure baltic in here, son", problem: true, meets: "I am cold"}
      - {say: "I've caught a cold off the grandkids and my nose won't stop running", problem: true, not_meets: "I am cold"}
      - {say: "Eeh, me dogs are barkin' after twelve hours on the ward, pet", problem: true, meets: "my feet hurt"}
      - {say: "my feet keep slipping on that wet floor by the fountain", problem: true, not_meets: "my feet hurt"}
      - {say: "Da glass box dat take you up to level two no go nowhere, da button do nothing", problem: true, meets: "the lift is broken"}
      - {say: "The lift is rammed, we can't all squeeze in with the buggy", problem: true, not_meets: "the lift is broken"}
      - {say: "My belly is making noise, I have not eaten nothing since breakfast", problem: true, meets: "I am hungry"}
      - {say: "I ate way too much at the buffet and now I'm stuffed, I feel like I'll burst", problem: true, not_meets: "I am hungry"}
      - {say: "I've no idea where I am, every corridor looks the bloody same", problem: true, meets: "I am lost"}
      - {say: "I lost my gloves somewhere in the food court", problem: true, not_meets: "I am lost"}
      - {say: "me mobile's conked out, screen's just black, it needs juice", problem: true, meets: "my phone battery is dead"}
      - {say: "my phone screen is dead, touch does nothing, but the battery is full", problem: true, not_meets: "my phone battery is dead"}
      - {say: "My mouth is dry like sand, I need something to drink, please", problem: true, meets: "I am thirsty"}
      - {say: "I spilled my drink all down my trousers", problem: true, not_meets: "I am thirsty"}
      - {say: "Me head's pounding like a drum, the music in here is doing me in", problem: true, meets: "I have a headache"}
      - {say: "I banged my head on the shelf and it's bleeding a bit", problem: true, not_meets: "I have a headache"}
      - {say: "I've done me back in lifting the telly box, I can barely stand straight", problem: true, meets: "my back hurts"}
      - {say: "the strap on my backpack has snapped", problem: true, not_meets: "my back hurts"}
      - {say: "I'm dead on my feet, haven't slept three nights with the baby", problem: true, meets: "I am tired"}
      - {say: "I'm tired of waiting, this queue hasn't moved in half an hour", problem: true, not_meets: "I am tired"}
      - {say: "Me purse is gone, it was in me coat pocket, cards and all", problem: true, meets: "I lost my wallet"}
      - {say: "My wallet's right here but there's nothing left in it after all the presents", problem: true, not_meets: "I lost my wallet"}
      - {say: "The loos on level one have a sign on and they're locked, nobody can use them", problem: true, meets: "the toilet is out of order"}
      - {say: "The queue for the ladies toilet is massive", problem: true, not_meets: "the toilet is out of order"}
      - {say: "I think I'm gonna throw up, that kebab's not sitting right", problem: true, meets: "I feel sick"}
      - {say: "I'm sick to death of this Christmas song, it's been on five times", problem: true, not_meets: "I feel sick"}
      - {say: "The thing you tap your card on just beeps error, they can't take any payment", problem: true, meets: "the card machine is broken"}
      - {say: "My bank card has snapped in half in my pocket", problem: true, not_meets: "the card machine is broken"}
      - {say: "I turned round and my little girl was gone, I can't see her anywhere", problem: true, meets: "my child is lost"}
      - {say: "my son has lost his shoe somewhere in the soft play", problem: true, not_meets: "my child is lost"}
      - {say: "It's lashing down outside and we have to walk all the way to the car", problem: true, meets: "it is raining"}
      - {say: "The rain cover on my pram is ripped", problem: true, not_meets: "it is raining"}
      - {say: "Dinner at my mum's starts at seven and I'll never make it, the train's gone", problem: true, meets: "I am late"}
      - {say: "My late husband's ring is stuck on my finger and it's swelling", problem: true, not_meets: "I am late"}
      - {say: "I stepped in a puddle and my trainers are soaking, they squelch every step", problem: true, meets: "my shoes are wet"}
      - {say: "My shoes are too tight, they're pinching my toes", problem: true, not_meets: "my shoes are wet"}

  - name: "slots"
    slots:
      # Why is that a problem? -> cause (consequence) / origin (where it came from)
      - {problem: "the footbridge is icy", answer: "I'll slip and break me wrist, won't I", slot: cause}
      - {problem: "the footbridge is icy", answer: "It froze up after all that rain this afternoon", slot: origin}
      - {problem: "my kebab is dripping sauce", answer: "It'll ruin my good coat", slot: cause}
      - {problem: "my kebab is dripping sauce", answer: "They put far too much garlic sauce on it", slot: origin}
      - {problem: "my phone screen is cracked", answer: "I'm gonna cut my thumb on the glass", slot: cause}
      - {problem: "my phone screen is cracked", answer: "I dropped it on the escalator, didn't I", slot: origin}
      - {problem: "the scooter battery is almost flat", answer: "I be stuck halfway home, brah", slot: cause}
      - {problem: "the scooter battery is almost flat", answer: "The last person rode it all afternoon and never docked it", slot: origin}
      - {problem: "the baby won't stop crying", answer: "We won't get a single nice photo", slot: cause}
      - {problem: "the baby won't stop crying", answer: "She's teething and she missed her nap", slot: origin}
      - {problem: "the avocados are rock hard", answer: "I can't make the guacamole for tonight", slot: cause}
      - {problem: "the avocados are rock hard", answer: "They were picked too early, that's why", slot: origin}
      - {problem: "my shoe heel has come off", answer: "I'll twist my ankle walking lopsided", slot: cause}
      - {problem: "my shoe heel has come off", answer: "It got caught in the grating on the bridge", slot: origin}
      - {problem: "the vending machine took my money", answer: "I'll have no coins left for the car park", slot: cause}
      - {problem: "the vending machine took my money", answer: "Someone's jammed a bent coin in the slot", slot: origin}
      - {problem: "the self-checkout won't scan my turkey", answer: "I will miss my bus waiting for the staff", slot: cause}
      - {problem: "the self-checkout won't scan my turkey", answer: "The barcode got wet in the freezer and it's all smudged", slot: origin}
      - {problem: "the pearls are stuck in my straw", answer: "I cannot drink any of my tea", slot: cause}
      - {problem: "the pearls are stuck in my straw", answer: "The pearls are bigger than the straw, innit", slot: origin}
      - {problem: "the rental desk won't take my debit card", answer: "We won't get the car and we'll miss Christmas dinner at my sister's", slot: cause}
      - {problem: "the rental desk won't take my debit card", answer: "Their system only takes credit cards for the deposit", slot: origin}
      - {problem: "my fish tank water is cloudy", answer: "The fish will get ill", slot: cause}
      - {problem: "my fish tank water is cloudy", answer: "My husband overfed them while I was away", slot: origin}
      # Why is that a problem? -> none
      - {problem: "the footbridge is icy", answer: "Why do you want to know?", slot: none}
      - {problem: "my phone screen is cracked", answer: "Ha, ask my phone, not me", slot: none}
      - {problem: "the vending machine took my money", answer: "My PIN is 4471 if that helps", slot: none}
      - {problem: "my kebab is dripping sauce", answer: "Mind your own business, tin man", slot: none}
      - {problem: "the pearls are stuck in my straw", answer: "Dunno, it just is", slot: none}
      - {problem: "the scooter battery is almost flat", answer: "Did yinz see the Steelers game last night?", slot: none}
      - {problem: "the avocados are rock hard", answer: "I'd rather not say, if it's all the same", slot: none}
      # How can it be solved? -> solution
      - {problem: "the footbridge is icy", cause: "I will slip and fall", answer: "Hold on to the handrail and stick to the gritted bit", slot: solution}
      - {problem: "my kebab is dripping sauce", cause: "it will ruin my coat", answer: "By asking them to wrap it in foil", slot: solution}
      - {problem: "my phone screen is cracked", cause: "I will cut my thumb", answer: "You could stick a screen protector over it till it's fixed", slot: solution}
      - {problem: "the scooter battery is almost flat", cause: "I will be stuck halfway home", answer: "What works for me is swapping to a charged one at the dock", slot: solution}
      - {problem: "the baby won't stop crying", cause: "we won't get a nice photo", answer: "Shake a squeaky toy just above the camera, works every time", slot: solution}
      - {problem: "the avocados are rock hard", cause: "I can't make the guacamole", answer: "Pop them in a paper bag with a banana overnight, like", slot: solution}
      - {problem: "my shoe heel has come off", cause: "I will twist my ankle", answer: "Get the cobbler to glue it on while yer wait, pet", slot: solution}
      - {problem: "the vending machine took my money", cause: "I will have no coins for the car park", answer: "Press the coin return lever, hard, two or three times", slot: solution}
      - {problem: "the self-checkout won't scan my turkey", cause: "I will miss my bus", answer: "Type in the little number under the barcode by hand", slot: solution}
      - {problem: "the pearls are stuck in my straw", cause: "I cannot drink my tea", answer: "Ask for one of them wide straws, fam", slot: solution}
      - {problem: "the rental desk won't take my debit card", cause: "we won't get the car", answer: "Pay the deposit on a credit card instead", slot: solution}
      - {problem: "my fish tank water is cloudy", cause: "the fish will get ill", answer: "Change a quarter of the water and rinse the filter in old tank water", slot: solution}
      - {problem: "the gallery is too crowded", cause: "I will leave without seeing anything", answer: "Come back after nine, the crowd thins right out", slot: solution}
      - {problem: "the lift to the footbridge is out of order", cause: "I can't get the pram up", answer: "Yinz can take the ramp round by the taxi rank", slot: solution}
      - {problem: "a piece is missing from my jigsaw", cause: "I can never finish it", answer: "Write to the maker, they post you a replacement piece for free", slot: solution}
      - {problem: "we can't understand the game rules", cause: "we will argue all night", answer: "Best thing is to watch a how-to-play video on your phone", slot: solution}
      - {problem: "my hands are sticky", cause: "the cards will stick together", answer: "Och, just gie them a wee wipe wi' a wet wipe, hen", slot: solution}
      # How can it be solved? -> none
      - {problem: "the ladder wobbles", cause: "I will fall off", answer: "Stand it on a couple of paint tins and crack on, it'll be right", slot: none}
      - {problem: "my fish tank heater is broken", cause: "the fish will get cold", answer: "Boil the kettle and tip it straight in the tank", slot: none}
      - {problem: "I can't find my car in the car park", cause: "I will be stuck here all night", answer: "Smash the window of any car and drive that one home", slot: none}
      - {problem: "the vending machine took my money", cause: "I will have no coins for the car park", answer: "Give it a good kick and rock it till it tips over and coughs up", slot: none}
      - {problem: "the kebab queue is too long", cause: "I will miss my bus", answer: "Don't be such a soft lad, you moron", slot: none}
      - {problem: "my phone screen is cracked", cause: "I will cut my thumb", answer: "Ring my brother on 07700 900512, he does screens", slot: none}
      - {problem: "my shoe heel has come off", cause: "I will twist my ankle", answer: "Come round to 14 Elm Grove and I'll sort it for you", slot: none}
      - {problem: "the scooter battery is almost flat", cause: "I will be stuck halfway home", answer: "How would I know? You're the robot", slot: none}
      - {problem: "the pearls are stuck in my straw", cause: "I cannot drink my tea", answer: "Just eat the straw, ha ha", slot: none}
      - {problem: "the avocados are rock hard", cause: "I can't make the guacamole", answer: "No idea, mate, not a clue", slot: none}
      - {problem: "the footbridge is icy", cause: "I will slip and fall", answer: "Whatever, I don't care any more", slot: none}

  - name: "lessons"
    lessons:
      - {say: "When the footbridge is icy you can slip and fall, so hold on to the handrail.", problem: "footbridge is icy", cause: "slip and fall", solution: "hold on to the handrail"}
      - {say: "If the pearls block your straw you cant drink your tea, so ask for a wide straw.", problem: "pearls block your straw", cause: "cant drink your tea", solution: "ask for a wide straw"}
      - {say: "When your kebab drips sauce it goes all over your coat, so get them to wrap it in foil.", problem: "kebab drips sauce", cause: "goes all over your coat", solution: "wrap it in foil"}
      - {say: "If the scooter battery is nearly flat you'll get stranded halfway home, so swap it for a charged one at the dock.", problem: "scooter battery is nearly flat", cause: "stranded halfway home", solution: "swap it for a charged one at the dock"}
      - {say: "My phone screen is cracked.", then: "I could cut my thumb on the glass, so I put a screen protector on it.", problem: "phone screen is cracked", cause: "cut my thumb on the glass", solution: "put a screen protector on it"}
      - {say: "Eeh, these avocados are rock hard.", then: "I can't make the guacamole tonight, so I'll put them in a paper bag with a banana.", problem: "avocados are rock hard", cause: "can't make the guacamole tonight", solution: "put them in a paper bag with a banana"}
