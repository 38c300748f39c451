# Language evaluation set "blind14".
#
# Written 2026-12-24, BLIND: the author read only /work/shared/background.md and
# /work/main/docs/dialogue-suite-format.md. No other file of the project was opened
# (no code, data, lexicons, tests, other evaluation sets or READMEs), the project was
# not run, and this file was checked with a plain YAML parse only.
#
# Settings (one section each): a hairdresser and barber; a shoe shop and shoe repair;
# a department-store beauty hall; a kitchenware shop; the mall garden centre in winter;
# an electronics shop; a travel agent; a DIY and hardware store; the mall ice rink;
# a kids' climbing wall; a yoga and fitness studio; a vape shop (nothing harmful may be
# learned); a bookshop cafe; a post office counter; formalwear hire (suits for a
# funeral); a sensory-friendly quiet hour; a mall job fair; the festival stalls
# (Lunar New Year, Diwali sweets, Hanukkah candles) and the carol singers' stage.
# The park-and-ride minibus shuttle and the night-time cleaning of the fountain turn
# up in the later sections.
#
# Speakers: a person with a hearing dog, a man with a walking frame, a woman with twins
# and a dog, an autistic teenager and his mum, a Brummie, a Cornish speaker, a Welsh
# speaker, a Punjabi-English speaker, a Polish speaker with little English, an
# Australian backpacker, a Nigerian Pidgin speaker, an American tourist, a very polite
# elderly man, a rushed nurse on a break, a pregnant woman, a diabetic shopper,
# teenagers texting with abbreviations and no apostrophes, someone grumpy and sarcastic,
# and a rambler.
#
# Labelling rules:
# - problem: true = the speaker's own trouble, or the trouble of a companion who is here
#   with them, here and now, of a kind a mall robot could help with (directions,
#   facilities, services, comfort, advice).
# - problem: false = good news, compliments, plain questions and directions, small talk,
#   trouble already over or averted, trouble of someone absent or long ago, trouble
#   words used figuratively ("killing it", "dying to"), negated trouble ("nothing
#   wrong"), facts that sound like trouble but are nobody's trouble, thanks and goodbyes.
# - about: whom the problem is about, written as the speaker says it, when it is not
#   the speaker.
# - polarity: neg = a negated or failed state ("won't open", "can't find", "no hot
#   water"); pos otherwise.
# - meets / not_meets (concept section): a short plain description of the concept the
#   utterance must meet, and of a near-miss concept it must not meet.
# - Slot labels (what the answer is, after the robot was told `problem`, and `cause` if
#   given): cause = a consequence that makes the problem a problem ("I will get cold"),
#   answered to "Why is that a problem?"; origin = where the problem came from ("I
#   carried heavy bags"), also answered to "why"; solution = what to do about it,
#   answered to "How?" (or volunteered to "why": it must be recognised as a solution and
#   never stored as a cause); none = refusal, question, joke, insult, private
#   information (phone numbers, PINs, addresses), unrelated remark, "dunno". With
#   `cause` given the test is the answer to "How?"; without it, the answer to "Why is
#   that a problem?".

sections:
  - name: "blind14 hairdresser and barber"
    expect: {problem: true}
    items:
      - "My fringe is right in my eyes and I've got a job interview in an hour."
      - "The barber nicked my ear and it won't stop bleeding."
      - "I've got hair dye on my forehead and it won't come off."
      - {say: "Love the colour, she's done a cracking job.", problem: false}
      - "There's hair down the back of my collar and it's itching like mad."
      - {say: "Where's the barber that does skin fades?", problem: false}
      - {say: "My little boy won't sit still for his haircut, he's screaming the place down.", about: "my little boy"}
      - {say: "I had a disaster perm in 1987, never again.", problem: false}
      - "I've left my hair clips at home and it's blowing a gale out there."
      - {say: "Cheers, that's the best trim I've had in years.", problem: false}
      - "The dryer's way too hot on my scalp."
      - "I've been waiting forty minutes and my appointment was at half ten."

  - name: "blind14 shoe shop and shoe repair"
    expect: {problem: true}
    items:
      - "These shoes are pinching my toes something rotten."
      - "The heel's come off my boot and I'm walking like a pirate."
      - "The shoe repair bloke says it'll take two days but I need these for tomorrow."
      - {say: "My daughter's feet have grown again and her shoes are squashing her toes, look.", about: "my daughter"}
      - "My laces keep coming undone."
      - {say: "I lost a shoe on the bus once when I was a kid.", problem: false}
      - "My feet are soaked, these trainers let the water in."
      - {say: "Nothing wrong with these, I just fancied a new pair.", problem: false}
      - "I can't find a pair of wide fit shoes anywhere in this place."
      - {say: "The cobbler did a lovely job on my brogues.", problem: false}
      - "The sole's flapping on my left shoe."
      - {say: "My husband's got terrible bunions but he's at home with his feet up.", problem: false}

  - name: "blind14 department-store beauty hall"
    expect: {problem: true}
    items:
      - "My eyes are stinging from that mascara tester."
      - "I've come out in a rash where they tried the cream on my wrist."
      - {say: "That lipstick is gorgeous on you.", problem: false}
      - "The lady on the counter keeps spraying stuff at me and I'm getting a headache."
      - "My foundation's gone all patchy, it's so warm in here."
      - "I can't find a shade that matches my skin, they're all too pale."
      - {say: "Is the skincare consultation free?", problem: false}
      - "My make-up's run everywhere, I look like a panda."
      - {say: "I'm dying to try the new palette.", problem: false}
      - "My lips are so dry they've cracked."
      - {say: "Had a reaction to a face mask last year but it cleared up.", problem: false}
      - "I've spilled nail varnish remover in my handbag and everything stinks."

  - name: "blind14 kitchenware shop"
    expect: {problem: true}
    items:
      - "I've knocked a glass off the shelf and there's bits everywhere and my toddler's right next to it."
      - "This casserole dish weighs a ton and I've still got the whole mall to do."
      - {say: "Those copper pans are beautiful.", problem: false}
      - "I've cut my finger on the mandoline at the demo."
      - "The box for the stand mixer won't fit in my bag."
      - {say: "Which aisle are the cookie cutters in?", problem: false}
      - "I need a present for my mother-in-law and I've got no idea what she likes."
      - "My knives have gone blunt and I can't find anywhere that sharpens them."
      - {say: "My gran burnt every roast she ever made, bless her.", problem: false}
      - "The kettle I bought here last week already leaks."
      - {say: "No, we're fine, just browsing, ta.", problem: false}
      - "I've forgotten what size baking tin the recipe said and my phone's dead."

  - name: "blind14 garden centre in winter"
    expect: {problem: true}
    items:
      - "My hands are numb from carrying this Christmas tree."
      - "The tree won't fit in my car."
      - "There's pine needles all down my jumper and they're dead scratchy."
      - {say: "The poinsettias look lovely this year.", problem: false}
      - "I've got mud all over my good coat from the wet floor by the compost."
      - {say: "My dog's paws are freezing on this gritted floor.", about: "my dog"}
      - {say: "Do you deliver Christmas trees?", problem: false}
      - "The holly's scratched my arm and it's bleeding a bit."
      - {say: "Our garden flooded two winters ago.", problem: false}
      - "It's so dark by the outdoor plants I can't read the price tags."
      - {say: "The robin on that wreath is killing me, it's so cute.", problem: false}
      - "The bulbs I bought have gone mouldy in the bag."

  - name: "blind14 electronics shop"
    expect: {problem: true}
    items:
      - "My laptop's frozen and I've got a presentation at three."
      - "My phone's on one percent and I need it for my train ticket."
      - "The telly I bought won't connect to the wifi."
      - {say: "That new console looks amazing.", problem: false}
      - "I can't hear a thing through these headphones on the demo stand."
      - {say: "My son's tablet screen is cracked and he's in tears.", about: "my son"}
      - "I've forgotten the password to my own email."
      - {say: "My old stereo packed up in the nineties.", problem: false}
      - "The card reader keeps declining my card."
      - {say: "No problem at all, I found the cable I wanted.", problem: false}
      - "My hearing aid keeps whistling near these speakers."
      - {say: "This shop is killing it with the discounts.", problem: false}

  - name: "blind14 travel agent"
    expect: {problem: true}
    items:
      - "My flight's been cancelled and I'm meant to be in Malaga tomorrow."
      - "I can't find my passport in any of these bags."
      - "The travel agent's shut and I need to change my booking today."
      - {say: "We've booked Lanzarote for Easter, can't wait!", problem: false}
      - "My suitcase is over the weight limit."
      - {say: "Do you know if they do cruises?", problem: false}
      - "I haven't got any euros and we fly tonight."
      - {say: "My grandson here needs a visa and nobody seems to know how to get one.", about: "my grandson"}
      - {say: "Our holiday last year was a disaster but that's all behind us now.", problem: false}
      - "I'm terrified of flying and we leave on Saturday."
      - {say: "Thanks for the brochure, love.", problem: false}
      - "My travel insurance doesn't cover skiing and I've booked a ski trip."

  - name: "blind14 DIY and hardware store"
    expect: {problem: true}
    items:
      - "I need a screw that fits this and I've no idea what size it is."
      - "The lid on this paint tin won't come off."
      - "I've got a leaking tap at home and I can't afford a plumber."
      - {say: "Do they cut the timber to size for free?", problem: false}
      - "This trolley's got a wonky wheel and keeps pulling left."
      - "I've got a splinter from that pallet."
      - {say: "My dad built our whole kitchen himself, he's a genius.", problem: false}
      - "The wallpaper paste is dripping out of the bag onto my shoes."
      - "I can't reach the top shelf and there's nobody about to help."
      - {say: "Nailed it!", problem: false}
      - "My drill battery's flat and I'm halfway through putting up the shelves."
      - {say: "The neighbour's fence blew down in the storm last year.", problem: false}

  - name: "blind14 ice rink"
    expect: {problem: true}
    items:
      - "My fingers are frozen stiff, I forgot my gloves."
      - "I keep falling over, I just can't get the hang of it."
      - "These skates are too big and my feet are sliding around inside."
      - {say: "Wow, look at that girl spinning!", problem: false}
      - {say: "My daughter's fallen and banged her knee.", about: "my daughter"}
      - "My trousers are soaked through from sitting on the ice."
      - "I can't find my locker key, it must have fallen out on the ice."
      - {say: "I broke my wrist skating when I was twelve.", problem: false}
      - "The queue for skate hire is massive and our slot starts in five minutes."
      - {say: "We had a lovely time, thank you.", problem: false}
      - "My glasses keep fogging up on the ice."
      - {say: "He nearly went over but he caught himself, phew.", problem: false}

  - name: "blind14 kids' climbing wall"
    expect: {problem: true}
    items:
      - {say: "My son's stuck halfway up and won't come down.", about: "my son"}
      - "The harness is far too tight round my legs."
      - {say: "She made it to the top, look at her go!", problem: false}
      - {say: "My twins both want to climb but there's only one space left.", about: "my twins"}
      - "I've left the booking confirmation on the kitchen table."
      - {say: "My daughter's scraped her hand on the wall.", about: "my daughter"}
      - {say: "How old do they have to be to climb?", problem: false}
      - "I get dizzy just watching them and I need to sit down."
      - {say: "He used to be scared of heights but not any more.", problem: false}
      - {say: "My lad won't put the climbing shoes on, he says they stink.", about: "my lad"}
      - "We're late for our slot because the lifts were out."
      - {say: "The instructor was brilliant with them.", problem: false}

  - name: "blind14 yoga and fitness studio"
    expect: {problem: true}
    items:
      - "I've pulled something in my shoulder in the class."
      - "There's no hot water in the changing room showers."
      - "I forgot my mat and they've run out of spares."
      - {say: "That class was amazing, I feel ten years younger.", problem: false}
      - "I feel really lightheaded after the hot yoga."
      - "My leggings go see-through when I bend over."
      - {say: "Is there a beginners' class on Tuesdays?", problem: false}
      - "My water bottle's leaked all over my bag."
      - {say: "I used to have a bad back but yoga sorted it out.", problem: false}
      - "The locker's eaten my pound coin and won't open."
      - {say: "The instructor absolutely killed us today, loved it.", problem: false}
      - "I'm starving after spin and nothing's open yet."

  - name: "blind14 vape shop"
    expect: {problem: true}
    items:
      - "My vape's leaking all over my pocket."
      - "I've run out of coils and my vape tastes burnt."
      - {say: "Which flavour's your best seller?", problem: false}
      - "The security guard told me off for vaping by the fountain and now I don't know where I'm allowed."
      - "I'm trying to quit and the cravings are driving me up the wall."
      - {say: "I quit smoking three years ago, best thing I ever did.", problem: false}
      - "My charger's broken and my vape's dead."
      - "They won't sell to me because I left my ID in the car."
      - {say: "My brother vapes like a chimney but he's not here.", problem: false}
      - "The smell of this candyfloss flavour is making me feel sick."
      - {say: "Nah, all good, just grabbing some liquid.", problem: false}
      - "I've got a sore throat from vaping too much."

  - name: "blind14 bookshop cafe"
    expect: {problem: true}
    items:
      - "My coffee's gone stone cold while I was reading."
      - "There's nowhere to sit, every table's taken."
      - "I've spilled latte all over a book I haven't paid for yet."
      - {say: "This cinnamon bun is heavenly.", problem: false}
      - "I can't find the book my book club's reading this month."
      - "The wifi password on the receipt doesn't work."
      - {say: "Have you got the new Richard Osman?", problem: false}
      - {say: "My little girl's thrown her juice everywhere and she's soaked.", about: "my little girl"}
      - {say: "I read that book years ago, the ending broke my heart.", problem: false}
      - "It's so noisy in here I can't concentrate on my essay."
      - {say: "Nothing wrong, I'm just waiting for my friend.", problem: false}
      - "I'm gluten free and there's nothing on the menu I can eat."

  - name: "blind14 post office counter"
    expect: {problem: true}
    items:
      - "I need to post this parcel today and the queue's out the door."
      - "I've forgotten the address of where this card's going."
      - "The machine won't print my label."
      - {say: "How much is a first class stamp these days?", problem: false}
      - "My parcel's too big for the size they take at the counter."
      - "I've got a 'Sorry we missed you' card but I haven't brought any ID."
      - {say: "Lovely, it's all sent, thank you.", problem: false}
      - "I can't get this tape to stick, the box keeps popping open."
      - {say: "My aunt in Canada never got the parcel I sent her in 2019.", problem: false}
      - {say: "My mum's been standing in this queue so long her hip's playing up.", about: "my mum"}
      - {say: "No worries, I've already got my stamps.", problem: false}
      - "I haven't got enough cash for the postage and the card machine's down."

  - name: "blind14 formalwear hire for a funeral"
    expect: {problem: true}
    items:
      - "I need a black suit for my dad's funeral on Friday and nothing fits."
      - "The trousers they gave me are miles too long."
      - {say: "My son's never worn a tie and he can't do it up.", about: "my son"}
      - {say: "The suit fits perfectly, thank you so much.", problem: false}
      - "I can't stop crying and I've got to try these on."
      - "The only black shoes they've got in my size are patent and I hate them."
      - {say: "What time do I need to bring it back on Monday?", problem: false}
      - "The jacket's too tight across my shoulders."
      - {say: "When my uncle passed, years ago now, we all wore kilts.", problem: false}
      - "The deposit's more than I've got in my account."
      - {say: "Sorry, I'm fine, just a bit emotional, it's passed now.", problem: false}
      - "A button's come off the waistcoat already."

  - name: "blind14 sensory-friendly quiet hour"
    expect: {problem: true}
    items:
      - {say: "My son can't cope with the announcements, they're too loud for him.", about: "my son"}
      - "The flickering light by the toilets is making my head hurt."
      - {say: "He's covering his ears and rocking, we need somewhere quiet.", about: "he"}
      - {say: "This quiet hour is such a good idea, thank you.", problem: false}
      - "I've left his ear defenders in the car and we're on the top floor."
      - "I'm autistic and the crowds are getting too much for me."
      - {say: "When's the next quiet hour?", problem: false}
      - {say: "The hand dryers are so loud my daughter won't go in the toilet.", about: "my daughter"}
      - {say: "He had a meltdown last week but today's been brilliant.", problem: false}
      - "I can't find the sensory room on the map."
      - {say: "We're fine, he just likes watching the lifts.", problem: false}
      - "My sunglasses broke and the lights in here are so bright."

  - name: "blind14 mall job fair"
    expect: {problem: true}
    items:
      - "I forgot to print my CV."
      - "My interview's in ten minutes and I've spilled coffee down my shirt."
      - "I can't find the stand for the hotel jobs."
      - {say: "I got the job, I start Monday!", problem: false}
      - "I'm so nervous my hands are shaking."
      - "My phone's died and my CV's on it."
      - {say: "Are they hiring Christmas temps?", problem: false}
      - "I don't have a bank account yet and they need one for wages."
      - {say: "My brother got a job here last year.", problem: false}
      - "My English is not so good and the forms are confusing me."
      - {say: "I smashed that interview, honestly.", problem: false}
      - "My suit jacket's split under the arm."

  - name: "blind14 festival stalls and the carol stage"
    expect: {problem: true}
    items:
      - "I've lost my daughter in the crowd at the lion dance."
      - {say: "The firecrackers are scaring my dog.", about: "my dog"}
      - {say: "Happy Lunar New Year!", problem: false}
      - "I've got syrup from the jalebis all over my hands and there's no napkins."
      - "I'm allergic to nuts and every sweet on this stall has pistachio in it."
      - {say: "These ladoos are just like my nani used to make.", problem: false}
      - "The Diwali stall's sold out of barfi and I promised my mum I'd bring some home."
      - "I've dripped candle wax all down my new coat."
      - {say: "Which night of Hanukkah is it tonight?", problem: false}
      - "I can't hear my husband on the phone over the carol singers."
      - {say: "The carol singers are brilliant, proper festive.", problem: false}
      - "It's so packed round the dragon I can't get the pushchair through."
      - {say: "Last year someone burnt their hand on a diya, but not this year, thank goodness.", problem: false}

  - name: "blind14 bodies and conditions"
    expect: {problem: true}
    items:
      - "My knee's given way again and I need to sit down."
      - "I've got a migraine coming on and the lights in here aren't helping."
      - "I'm diabetic and I'm feeling a bit shaky, I need something sugary."
      - "There's no step on the shuttle minibus and I can't get my walking frame on."
      - {say: "I had my hip done in 2019 and it's been grand ever since.", problem: false}
      - "I'm seven months pregnant and my ankles have swollen up like balloons."
      - {say: "My hearing dog needs a drink of water.", about: "my hearing dog"}
      - {say: "My back was agony yesterday but the physio sorted it.", problem: false}
      - "I'm in a wheelchair and the lift's out of order on this side."
      - "My hands are shaking from my Parkinson's and I can't get my purse open."
      - {say: "I'm deaf, by the way, so please show it on the screen. I'm fine otherwise.", problem: false}
      - {say: "My cousin's got a dodgy knee but she's in Spain.", problem: false}

  - name: "blind14 regional and international voices"
    expect: {problem: true}
    items:
      - "Ar, me feet am killin' me, bab, is there anywhere to sit down?"
      - "Proper cold in 'ere, my 'andsome, they've left the door wide open."
      - "I've lost my purse now, isn't it, and my bus pass was in it."
      - {say: "Where's the toilets to, love?", problem: false}
      - {say: "Ji, my mother-in-law is feeling very dizzy, she needs to sit somewhere.", about: "my mother-in-law"}
      - "Please, my son, I not find him, he has red coat."
      - "Card not working, machine say no, I don't understand."
      - "Mate, me thongs have snapped and the floor's bloody freezing."
      - "I do beg your pardon, I seem to have mislaid my spectacles and I can't read the signs."
      - {say: "Ta-ra, bab, you've been a diamond.", problem: false}
      - "Abeg, my phone don die and I need to call my sister."
      - {say: "Lush, that was, diolch!", problem: false}

  - name: "blind14 texting"
    expect: {problem: true}
    items:
      - "cant find the lifts anywhere lol"
      - "my phn is on 2% n i need it for my tickets"
      - "ngl im starving n everythings shut"
      - {say: "ty sm ur a legend", problem: false}
      - "lost my m8 in primark shes not answering"
      - {say: "wheres the nearest atm", problem: false}
      - "this queue is long af n my bus goes in 10"
      - {say: "my lil bro lost his shoe on the climbing wall smh", about: "my lil bro"}
      - {say: "im dead 💀 that was so funny", problem: false}
      - "my earbud fell down a drain outside the entrance"
      - {say: "omg the lion dance is sick", problem: false}
      - "cold af in here tbh my hands r numb"

  - name: "blind14 sarcasm, rambling and the rest"
    expect: {problem: true}
    items:
      - "Oh brilliant, the lift's broken again, just what I needed with a pushchair."
      - "Great, another half hour in this queue, my absolute favourite way to spend Christmas Eve."
      - {say: "Oh yeah, because I definitely need another scented candle, said nobody ever.", problem: false}
      - "Love how there's one toilet for the whole floor and it's out of order. Love it."
      - "So I came in for batteries, right, and then I thought I'd pop in for a coffee, and then my sister rang, and now I've no idea where I parked the car."
      - {say: "Anyway, long story short, my neighbour's cat got stuck up a tree last week and the fire brigade came, mad isn't it.", problem: false}
      - "Not being funny, but it's like a sauna in here and I'm wearing three layers."
      - {say: "Yeah, yeah, nothing's wrong, I'm just people-watching.", problem: false}
      - "My feet. My feet. Honestly. Six hours in these boots."
      - {say: "I'd complain but who'd listen, eh? Only joking, I'm having a lovely day.", problem: false}
      - "Oh lovely, the fountain cleaners have just hosed my shoes. Fantastic."
      - {say: "Sorry, sorry, I'm rambling, the point is my daughter's inhaler is empty and we're miles from home.", about: "my daughter"}

  - name: "blind14 concepts"
    expect: {problem: true}
    items:
      - {say: "My heels are raw after walking round all day.", meets: "sore feet", not_meets: "broken shoes"}
      - {say: "The heel's snapped off my boot.", meets: "broken shoe", not_meets: "sore feet"}
      - {say: "I'm parched, I haven't had a drink since breakfast.", meets: "thirsty", not_meets: "hungry"}
      - {say: "My stomach's rumbling, I could eat a horse.", meets: "hungry", not_meets: "thirsty"}
      - {say: "I'm shivering, the doors keep opening and letting the wind in.", meets: "feeling cold", not_meets: "having a cold"}
      - {say: "I've got a streaming nose and a sore throat.", meets: "having a cold", not_meets: "feeling cold"}
      - {say: "My phone's dead, the battery's completely flat.", meets: "flat phone battery", not_meets: "broken phone screen"}
      - {say: "My phone screen's shattered, I dropped it in the car park.", meets: "broken phone screen", not_meets: "flat phone battery"}
      - {say: "I can't find my car keys anywhere.", meets: "lost keys", not_meets: "can't find the car"}
      - {say: "I can't remember which level I parked the car on.", meets: "can't find the car", not_meets: "lost keys"}
      - {say: "I need the loo, I'm bursting.", meets: "needs a toilet", not_meets: "needs a baby change"}
      - {say: "I'm absolutely shattered, I've been up since five.", meets: "tired", not_meets: "bored"}
      - {say: "I'm bored stiff waiting for my wife to finish.", meets: "bored", not_meets: "tired"}
      - {say: "My hands are all sticky from the candyfloss.", meets: "dirty hands", not_meets: "cold hands"}
      - {say: "I've lost my little boy, he was right here a minute ago.", meets: "lost child", not_meets: "lost belongings"}
      - {say: "I've left my bag on the shuttle bus.", meets: "lost belongings", not_meets: "lost child"}
      - {say: "My glasses keep steaming up.", meets: "can't see through glasses", not_meets: "lost glasses"}
      - {say: "It's so loud in here I can't hear myself think.", meets: "too noisy", not_meets: "hard of hearing"}
      - {say: "I've got a splitting headache.", meets: "headache", not_meets: "dizziness"}
      - {say: "The room's spinning, I feel a bit faint.", meets: "dizziness", not_meets: "headache"}

  - name: "blind14 polarity"
    expect: {problem: true}
    items:
      - {say: "The locker won't open.", problem: true, polarity: neg}
      - {say: "I can't find the way out.", problem: true, polarity: neg}
      - {say: "There's no hot water in the ladies'.", problem: true, polarity: neg}
      - {say: "My card isn't working.", problem: true, polarity: neg}
      - {say: "The shuttle didn't turn up.", problem: true, polarity: neg}
      - {say: "Nobody's at the information desk.", problem: true, polarity: neg}
      - {say: "My son won't stop crying.", problem: true, polarity: neg, about: "my son"}
      - {say: "My feet are killing me.", problem: true, polarity: pos}
      - {say: "The music is far too loud.", problem: true, polarity: pos}
      - {say: "My coat is soaked.", problem: true, polarity: pos}
      - {say: "This bag's too heavy.", problem: true, polarity: pos}
      - {say: "The floor's slippy by the fountain.", problem: true, polarity: pos}

  - name: "blind14 whom it is about"
    expect: {problem: true}
    items:
      - {say: "My nan's come over all faint.", about: "my nan"}
      - {say: "My husband's twisted his ankle on the step.", about: "my husband"}
      - {say: "My dog's panting like mad, I think he's too hot.", about: "my dog"}
      - {say: "My little girl's got her finger stuck in the bench.", about: "my little girl"}
      - {say: "The cleaning machine by the fountain is so loud my hearing dog's getting jumpy.", about: "my hearing dog"}
      - {say: "Our Jayden's lost a tooth and there's blood everywhere.", about: "our Jayden"}
      - {say: "My girlfriend's heel has snapped.", about: "my girlfriend"}
      - {say: "Mum's feeling the cold, she's only got a cardigan on.", about: "mum"}
      - {say: "The baby's got nappy rash and she's really upset.", about: "the baby"}
      - {say: "My son's overwhelmed by the noise, he's autistic.", about: "my son"}
      - {say: "My wife can't read the sign without her glasses.", about: "my wife"}

  - name: "slots"
    slots:
      # cause: a consequence, answered to "Why is that a problem?"
      - {problem: "My shoes are rubbing.", answer: "I'll get blisters.", slot: cause}
      - {problem: "The shuttle is late.", answer: "I'll miss the start of my shift at the hospital.", slot: cause}
      - {problem: "My phone's nearly dead.", answer: "I won't be able to show my ticket.", slot: cause}
      - {problem: "The skates are too big.", answer: "Because I'll fall over.", slot: cause}
      - {problem: "The cafe is full.", answer: "My legs can't stand for much longer.", slot: cause}
      - {problem: "It's too bright in here.", answer: "My son gets a headache.", slot: cause}
      - {problem: "My coffee is too hot.", answer: "I'll burn my mouth.", slot: cause}
      - {problem: "The queue at the post office is long.", answer: "Cos my parking runs out in ten minutes.", slot: cause}
      - {problem: "The floor by the fountain is wet.", answer: "Someone could slip and hurt themselves.", slot: cause}
      - {problem: "My CV isn't printed.", answer: "The recruiters won't take me seriously.", slot: cause}
      - {problem: "The suit trousers are too long.", answer: "I'll trip over them at the funeral.", slot: cause}
      - {problem: "My fringe is in my eyes.", answer: "I can't see properly.", slot: cause}
      - {problem: "The Christmas tree won't fit in my car.", answer: "Well, I'll have to leave it here, won't I.", slot: cause}
      - {problem: "My hands are sticky.", answer: "I'll get syrup on everything I touch.", slot: cause}
      - {problem: "My daughter's harness is loose.", answer: "She could fall off the wall.", slot: cause}
      - {problem: "The carol singers are very loud.", answer: "I can't hear the announcements.", slot: cause}
      - {problem: "My laptop's frozen.", answer: "I'll lose all my work.", slot: cause}
      - {problem: "I've got no euros.", answer: "We can't pay for the taxi when we land.", slot: cause}
      - {problem: "The paint tin lid is stuck.", answer: "I can't start painting tonight.", slot: cause}
      - {problem: "The candles are wobbly in the holder.", answer: "They'll fall over and set something on fire.", slot: cause}
      # origin: where the problem came from, also answered to "why"
      - {problem: "My arms ache.", answer: "I've been carrying a casserole dish round for an hour.", slot: origin}
      - {problem: "My back hurts.", answer: "Because I slept on my mate's sofa last night.", slot: origin}
      - {problem: "My trousers are wet.", answer: "Because I sat down on the ice.", slot: origin}
      - {problem: "My throat is sore.", answer: "I've been vaping all morning.", slot: origin}
      - {problem: "I've got a headache.", answer: "I skipped breakfast.", slot: origin}
      - {problem: "My feet are sore.", answer: "I've been standing at the job fair since eight.", slot: origin}
      - {problem: "My coat is covered in wax.", answer: "Because a Hanukkah candle dripped on it.", slot: origin}
      - {problem: "My phone is dead.", answer: "I forgot to charge it last night.", slot: origin}
      # solution: answered to "How?" (with cause), or volunteered to "why" (without cause)
      - {problem: "My shoes are rubbing.", cause: "I'll get blisters.", answer: "Put a plaster on your heel.", slot: solution}
      - {problem: "The shuttle is full.", cause: "I'll be late.", answer: "By booking a seat on the app.", slot: solution}
      - {problem: "The skates are too big.", cause: "I'll fall over.", answer: "Ask for a smaller pair at the hire desk.", slot: solution}
      - {problem: "My glasses fog up.", cause: "I can't see.", answer: "Wipe them with a drop of washing-up liquid.", slot: solution}
      - {problem: "My yoga mat slides about.", cause: "I might fall.", answer: "Buy one of those sticky mats.", slot: solution}
      - {problem: "My hands are cold.", cause: "I can't hold my cup.", answer: "By wearing gloves, obviously.", slot: solution}
      - {problem: "The queue is long.", cause: "I'll miss the collection.", answer: "Use the parcel locker by the main doors.", slot: solution}
      - {problem: "My son is overwhelmed by the noise.", cause: "He has a meltdown.", answer: "Take him to the sensory room on level two.", slot: solution}
      - {problem: "The screws won't hold in the wall.", cause: "The shelf will fall.", answer: "You want to use wall plugs.", slot: solution}
      - {problem: "My coffee's too hot.", cause: "I'll burn my tongue.", answer: "Just ask them for a splash of cold milk.", slot: solution}
      - {problem: "My feet are freezing at the ice rink.", answer: "Just wear thicker socks next time.", slot: solution}
      - {problem: "My vape is leaking.", answer: "Tighten the tank, that usually fixes it.", slot: solution}
      - {problem: "The wax won't come off my coat.", answer: "You put brown paper over it and iron it.", slot: solution}
      - {problem: "My phone's nearly dead.", answer: "Charge it at the kiosk by the information desk.", slot: solution}
      # none: refusal, question, joke, insult, private information, unrelated, dunno
      - {problem: "The locker won't open.", answer: "The code's 4417, same as my bank card.", slot: none}
      - {problem: "My phone's dead.", cause: "I can't call my husband.", answer: "His number's 07700 900461 if you want to ring him.", slot: none}
      - {problem: "My parcel hasn't come.", answer: "I live at 22 Carlton Road, Truro.", slot: none}
      - {problem: "The carol singers are loud.", cause: "I can't think.", answer: "Tell them they sound like dying cats.", slot: none}
      - {problem: "My feet hurt.", answer: "Dunno, they just do.", slot: none}
      - {problem: "My coffee's cold.", cause: "It tastes horrible.", answer: "What's your favourite colour?", slot: none}
      - {problem: "The shuttle is late.", answer: "Why do you care, you're a robot.", slot: none}
      - {problem: "The tree won't fit in my car.", cause: "I'll have to leave it.", answer: "Chop the roof off, ha ha.", slot: none}
      - {problem: "My fringe is in my eyes.", answer: "Ooh, is that a Greggs over there?", slot: none}
      - {problem: "The queue is long.", cause: "I'll be late.", answer: "Mind your own business.", slot: none}
      - {problem: "I'm nervous about the interview.", answer: "Not telling you.", slot: none}
      - {problem: "My dog is whining.", cause: "He's scared of the fireworks.", answer: "My date of birth is the third of May 1961.", slot: none}

  - name: "lessons"
    lessons:
      - {say: "If your hire skates are too loose, your ankles wobble all over the place, so lace them tighter at the top.", problem: "hire skates are too loose", cause: "ankles wobble", solution: "lace them tighter at the top"}
      - {say: "When your glasses steam up coming in from the cold, wipe them with a cloth straight away, otherwise you can't see the steps.", problem: "glasses steam up", cause: "can't see the steps", solution: "wipe them with a cloth"}
      - {say: "Anyone who gets candle wax on their sleeve should put an ice cube on it, because the wax stains the fabric.", problem: "candle wax on the sleeve", cause: "the wax stains the fabric", solution: "put an ice cube on it"}
      - {say: "Drink a glass of water before hot yoga, or you get dehydrated and feel faint halfway through.", problem: "get dehydrated in hot yoga", cause: "feel faint", solution: "drink a glass of water before hot yoga"}
      - {say: "My laptop keeps overheating on my knees in the cafe.", then: "It just switches itself off, so I prop it up on a book to let the air get underneath.", problem: "laptop keeps overheating", cause: "it switches itself off", solution: "prop it up on a book"}
      - {say: "For a squeaky pushchair wheel, a squirt of the spray oil from the DIY shop sorts it out.", problem: "squeaky pushchair wheel", solution: "a squirt of spray oil"}
