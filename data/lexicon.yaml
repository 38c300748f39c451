# Word classes the semantic analyser uses. Lower-case; multi-word entries are phrases.
# Changing these changes how utterances are read: run `make test` (the dialogue suites) after.

# Words that only fill space; dropped before analysis ("Well, um, it is freezing").
fillers: [wah, well, um, umm, uh, uhh, er, erm, hmm, hm, oh, ah, like, so, okay so, you know, i mean, actually, honestly, yalla,
  well now,
  hai ram, hey ram, "oh no, no, no", oh no no no,
  ah no, aw no, och no, ach no, ay no, ay, ay ay ay, ay dios mio, ay caramba, ai no, aiya, aiyo, aiyah, eeh, ai, olá, ola,
  basically, phew, whew, brr, brrr, gosh, wow, oof, jeez, geez, yikes, oh no, oh dear, oh man, oh boy, just,
  anyway, hey robot, ok so, oops, whoops, uh oh, excuse me, dear me, blimey, crikey, oh god, omg, darn, drat,
  dang, oh crap, oh damn, sorry to bother you, listen, hopefully, sod it, oh sod it, screw it, bugger it,
  damn it, dammit, not being funny but, not being funny, no offence but, no offense but, not gonna lie,
  not going to lie, to be honest, to be fair, don't get me wrong but, i'm not gonna lie, i must say,
  i have to say, i've got to say, i gotta say, forgive the intrusion, pardon the intrusion,
  forgive me, bruh, uff, i don't want to make a fuss but, "i don't want to make a fuss, but", i hate to complain but,
  "i hate to complain, but", i'm not one to complain but, "i'm not one to complain, but",
  i don't want to be a pain but, "i don't want to be a pain, but", sorry to be a pain but,
  "sorry to be a pain, but", i don't mean to moan but, "i don't mean to moan, but",
  och, ach, meh, bah, tut, tsk, pfft, pff, "c'mon", "aw, c'mon", hmph, pah, huh, eh, i declare, well i declare, mais, let me think, let me see, "let's see", lemme think,
  lemme see]

# Asides of text speak, said anywhere and meaning nothing for the problem ("I'm dying to see it tbh").
asides: ["n'at", tbh, honestly, ngl, imo, imho, tbf, fr, lowkey, tho, icl, ffs, rn, innit, i'm telling you, i am telling you,
  i tell you, i'll tell you, i will tell you, i must say, i have to say, i've got to say, so it has, so it is, so it does, so he is, so she is, so he has, so she has,
  so they are, so they have, so i am, so i have, so we are, so it was, so it did, touch wood, knock on wood, fingers crossed,
  i'm just saying, i am just saying, just saying, i'm only saying, just sayin, i swear, i swear to god,
  so she won't, so he won't, so it won't, so they won't, so she will, so he will, so it will,
  # Singlish, Malay and Filipino particles that only colour what is said ("so irritating lah")
  lah, leh, lor, loh, mah, hor, sia, wor, po,
  # what only says the question was welcome
  now you come to mention it, now you mention it, now that you mention it, since you ask,
  come to think of it, now i think about it,
  # a closing word or plea to a companion that says nothing of the trouble
  seriously, can we go, can we go now, can we go home]

# The words a yes may carry that only say the robot's own question again ("Is something bothering
# you?", "Is it possible to solve this?") or hedge it: "Yes o, something is worrying me.", "Aye,
# happen it is.", "Yes, it must be solved.", "Well, yes, since you ask.". Lemmas; pronouns,
# auxiliaries and particles need no entry. A yes with any other word says more than yes.
echoes: [be, have, something, thing, problem, bit, way, course, bother, worry, trouble, bug, annoy, upset,
  possible, solve, fix, sort, help, do, mean, think, guess, hope, suppose, reckon, say, imagine,
  believe, expect, ask, happen, fair, sure, true, afraid, kind, kinda, sorta, definitely,
  certainly, probably, maybe, perhaps, really, honestly, actually, indeed, absolutely, totally,
  quite, rather, pretty, very, so, then, too, well, like, now, also, still, just,
  # polite particles closing a Thai, Malay or Singaporean yes ("Yes krap.", "Can lah.")
  krap, khrap, kha, ka, na, lah, leh, loh,
  # how much, said after a yes ("Yes, a little.", "Sí, yes, a lot."), and a yes in Spanish
  little, lot, much, sí, si, claro, bet, right, ma'am,
  # Singlish "got": there is ("Yes lah, got.")
  got]

# Mild oaths said as intensifiers ("bleedin' typical", "flippin' 'eck"); the words also have
# meanings of their own ("it won't stop bleeding"), so only a piece of complaint reads them so.
expletives: [bleeding, bleedin, blooming, bloomin, flaming, flipping, flippin, frigging, friggin,
  freaking, freakin, effing, bloody, ruddy, bleddy, sodding, bally, blinking, blinkin]

# Laughter said with something that sounds like trouble: perhaps a joke, so the robot asks
# "Is that a problem for you?" instead of taking it as one ("I'm dying for a bargain, haha.").
laughter: [ha, haha, hahaha, ho ho, ho ho ho, hahah, ahaha, hehe, hehehe, lol, lolol, lool, lmao, lmfao, rofl, ha ha, ha ha ha, heh,
  hahahaha, jaja, jajaja, jajajaja, jeje, hihi, hihihi, kkk, kkkk, kkkkk, kekeke, lmaoo, xd]


# Everyday words the spelling dictionaries lack, so they are never "corrected" ("cuppa" is not
# "culpa", "tenner" is not "tender").
everyday: [wabbit, krap, khrap, kha, lah, leh, loh, mins, hrs, secs, cuppa, fiver, tenner, kiddo, brassic, offie, innit, chuffed, manky, naff, faff, bairns, cardie,
  brekkie, sarnie, butty, bevvy, biccy, choccy, ciggie, wellies, brolly, trackies, footie, telly, loos,
  howay, eish, nowt, owt, bruv, lovey, mam, slippy, nithered, scundered, crackered, gert,
  wahala, summat, gloopy, gloppy, yalla, drookit, yeth, courth, rabb]
# Openers of dismay: what follows them is taken as something that went wrong ("Oops, I spilled it").
dismay: [oh no, ah no, ay no, "ay, no", qué desastre, que desastre, ay dios mío, ay dios mio,
  dios mío, dios mio, "ay, dios mio", "ay, dios mío", madre mía, madre mia, duw, duw duw,
  alamak, aduh, aduhai, yalla, oh come on, aw come on,
  "aw, c'mon", "oh, c'mon", oops, whoops, uh oh, oh dear, dear oh dear, dear me, damn, drat, darn, blimey, crikey, oh god, omg, argh,
  ugh, oh man, dang, oh crap, oh damn, oh boy, typical, great just great, shoot, crap, bugger, nooo, noooo,
  ouch, ow, oww, eww, ew, yuck, yikes, jeez, oh gosh, oh my god, oh my gosh, bloody hell, oh hell, oh heck,
  heck, flaming heck, flamin heck, flamin eck, flipping heck, flippin heck, flippin eck, ruddy heck,
  just my luck, for god's sake, for goodness sake, oh for goodness sake, ffs, sod it, oh sod it,
  screw it, bugger it, damn it, dammit, howay, eish, not again, oh not again, why me,
  brilliant just brilliant, perfect just perfect, fantastic just fantastic, wonderful just wonderful,
  lovely just lovely, marvellous just marvellous, charming just charming, that's just great,
  for goodness' sake, oh for goodness' sake, not now, oh not now,
  that's just perfect, that's just brilliant, that's just typical, what a day, what a morning,
  what a nightmare, what a palaver, what a carry on, what a carry-on, aiee, aiyo, aiyah, aiya,
  that's just marvellous, that's just lovely, that's just wonderful, that's just fantastic,
  heck, flipping heck, flippin heck, flipping eck, flaming heck, blooming heck, bloomin heck,
  bleeding hell, bleedin hell, hell's bells, mamma mia, ay caramba, aiyoh,
  que chatice, que saco, que pena, ai que chatice, vai de mine, doamne, eyvah, ya salam, ya rabb, ya rab, ya rabbi, ya allah, trời ơi, troi oi]

# Parts of the body: what is said of them is a problem unless it is good ("My head is pounding").
body: [head, back, foot, feet, leg, legs, knee, knees, arm, arms, hand, hands, ear, ears, eye, eyes, tooth, teeth,
  stomach, tummy, belly, throat, neck, shoulder, shoulders, chest, nose, skin, ankle, ankles, wrist, finger, fingers,
  toe, toes, hip, hips, lips, mouth, muscles, joints, hair, eyebrow, eyebrows, brow, brows,
  heels, palm, palms, calf, calves, gums, bum,
  # and, from WordNet's body_part tree, the ones people name when they hurt
  fingertip, fingertips, fingernail, fingernails, toenail, toenails, thumb, thumbs,
  elbow, elbows, face, jaw, gums, shin, shins, thigh, thighs, forearm, spine, ribs, chin, cheek,
  cheeks, forehead, scalp, eyelid, eyelids, kneecap, armpit, lip, bum, bladder]

# Animals one is with: what is said of them is meant ("My dog is sick"), and whom it is about
# stays beside the key, as for people ("Our puppy is shivering" meets "I'm shivering").
pets: [dog, cat, puppy, pup, kitten, pet, hamster, rabbit, horse, bird, parrot, budgie, doggy, doggo,
  pooch, kitty]

# Everyday names of people close to one that WordNet's people (data/wordnet.yaml) lack.
kin: [mam, mammy, da, ma, pa, nanny, wean, fella, bloke, bestie, date, stepdad, stepmum, kiddo, bride, ex,
  groom, bridesmaid, bridesmaids, fiancee, fiancée, fiance, fiancé, best man, page boy, flower girl]
# Who is "her" and who is "him": a way to help a son ("give him a banana") is said with "her"
# for a daughter. Anyone else keeps the pronoun it was taught with.
female: [she, her, wife, daughter, mum, mam, mammy, mom, mother, ma, nan, nana, nanny, gran,
  granny, grandma, grandmother, granddaughter, sister, girlfriend, aunt, auntie, niece, girl, lass, missus,
  stepmum, lady, woman]
# Children, for whom the one spoken to does what helps ("you should ask at the desk", not
# "your son should").
young: [son, daughter, kid, kids, child, children, baby, babies, toddler, toddlers, boy, girl,
  boys, girls, twins, grandson, granddaughter, grandkids, grandchildren, one, ones, wean, bairn,
  bairns, kiddo, kiddies, lad, lass, little, nipper, tot, tots]
male: [he, him, husband, son, dad, da, daddy, father, pa, grandad, granddad, grandpa,
  grandfather, grandson, brother, boyfriend, uncle, nephew, boy, lad, fella, bloke, stepdad, man, hubby]

# Creatures that bother people where they are: one present is a problem ("There's a wasp round
# our table", "A pigeon keeps pecking at my chips"), keyed as the creature.
pests: [wasp, hornet, bee, mosquito, midge, spider, rat, cockroach, pigeon, seagull, gull,
  ant, flea, slug, fly]

# What small talk is about: a pleasant word before one of these ("Lovely weather for it, eh?",
# "Nice day though") is a remark, never a way to solve a problem ("A nice hot tea." is one).
small_talk: [weather, day, night, evening, morning, afternoon, weekend, time, christmas, view,
  sunshine, atmosphere, season, holiday, holidays, year, week, month]

# Troubles of a place whose absence is good news ("There was no queue at the tills"), not a
# lack of something needed ("There's no milk").
hassles: [queue, traffic, wait, delay, crowd, rain, noise, fuss, hassle, problem, rush, drama,
  bother, trouble, charge, fee, pricing, line]

# Mishaps WordNet 3.0 does not class as such, added to its (data/wordnet.yaml): one done to
# oneself or one's things is a problem ("I sliced my finger open", "I've laddered my tights").
mishaps: [strand, pinch, trap, jam, slice, snag, ladder, graze, chip, crack, smash, scuff, squash, burst, split, tangle, snap, ding, skin,
  scrape, key, melt, shrink, rip, tear, leak, drip, crick]

# Needs of the body that cannot wait: needing one is a problem ("I need the loo", "The baby needs
# changing", "My nan needs a sit down").
urges: [toilet, loo, bathroom, restroom, lavatory, wee, pee, poo, change, changing, sit, rest,
  lie, inhaler, medicine, doctor, nurse, ambulance, plaster]

# Verbs of a thing that stops doing its job ("The escalator has stopped", "The ticket has expired").
failures: [stop, fail, die, expire, overflow, jam, crash, freeze, break, leak, wobble, steam, flood, collapse,
  malfunction, shut, disappear, vanish, snap, burst, tear, rip, split, crack, shatter, smash, puncture,
  overheat, drag, fray, sag, rub, pop, ice, mist, fog, reject, decline, droop, wilt, burn, smoke,
  slide, slip, stick, sink, sting, throb, drip, smudge, smear, pinch, shed, seize, lock,
  squeak, squeal, screech, whine, rattle, creak, grind, flicker, crackle, buzz, hiss, melt,
  flake, peel]

# States of a thing that is wrong which WordNet 3.0 does not class so, added to its
# (data/wordnet.yaml): "my code is invalid", "the stairs are slippery".
wrong_states: [slimy, soggy, crusty, mouldy, moldy, invalid, slippery, gloopy, gloppy, blunt, icy, faulty, blocked, unreadable, expired, loose, wobbly, buckled, roped, cordoned,
  fenced, taped,
  wonky, bent, smudged, chipped, scuffed, dented, warped, crooked, lopsided, blurry, fuzzy, streaky,
  stripy, patchy, soggy, damp, uneven, cloudy, murky, mouldy, moldy, stale, rusty, frayed, faded,
  clogged, bunged, scratchy, ingrown]
# What a shop or its staff will do for one: "the optician will tighten the screws for free" is
# said as a way to solve it ("ask the optician to tighten the screws for free").
services: [tighten, fix, repair, mend, replace, sort, glue, stitch, adjust, file, refund,
  exchange, swap, unlock, reset, charge, lend, cut, clean, print, check, order, reserve, hold,
  keep, wrap, deliver, resize, straighten, polish, reheel, resole, patch, inflate, pump, top, put, sew,
  alter, shorten, hem, fit, change, stretch, loosen, sharpen, widen, heat, warm, sign, engrave,
  seal, dry, restring, tune, hoover]

# What a shop does with what it sells: "The chemist on the ground floor sells those little
# batteries" is said as a way ("buy the little batteries at the chemist on the ground floor").
selling: [sell, stock]
# What holds what one needs, so that its being empty is a trouble ("My wallet's empty", "the hand
# sanitiser's empty"); an empty car park or shop is none.
holders: [wallet, purse, tank, bottle, inhaler, dispenser, cartridge, flask, bowl, sanitiser,
  sanitizer, soap, pen, lighter, battery, card, account, meter, tub, jar, tin, fridge, cupboard]
# What is "out" when it can be seen or has been released ("the sun's out", "the new game is
# out"), not out of order or sold out.
showing: [sun, moon, star, sunshine, rainbow, blossom, flower, daffodil, bluebell, result, film,
  movie, album, book, game, trailer, episode, season, sale, iphone, edition, version, update]
# What a body needs or suffers that makes a companion behave so: "My son is crying." - "He's
# overtired." says where the crying came from, not what it leads to.
needs: [tired, overtired, exhausted, sleepy, hungry, starving, thirsty, teething, poorly, ill,
  unwell, jetlagged, overexcited, bored, lonely, scared, frightened, anxious, nervous, cold]
# What a pet does that tells something is wrong with it ("My dog is scratching all the time",
# "my parrot keeps plucking his feathers").
ailing: [scratch, whine, whimper, limp, shake, shiver, tremble, drool, cough, sneeze,
  pluck, bleed, vomit, squawk, howl, scoot, wheeze, snore]
# Words after which "round" is read as said ("walk round the shops"); after any other word
# ("The floor round the water feature is slippy") it is "around".
going_round: [walk, walking, go, going, went, come, coming, came, look, looking, run, running, turn,
  turning, drive, driving, get, getting, show, hand, pass, send, bring, sit, gather, move,
  wander, wandering, stroll, shop, shopping, ride, riding, fly, spin, all, right, back, way,
  trail, trailing, traipse, traipsing, push, pushing, carry, carrying, drag, dragging, chase,
  chasing, queue, queuing, queueing, follow, following, been, be, is, are, was, were, got]
# Words before "stood", "sat", "standing", "sitting" that make it the verb of the clause ("I've
# sat here", "tired of sitting in this queue"); after any other word it only says where.
standing: [i, we, you, he, she, they, it, who, "i'm", "we're", "you're", "he's", "she's", "they're",
  "i've", "we've", been, was, were, am, is, are, be, have, has, had, just, still, keep, kept,
  of, from, after, before, without, by, like, about, stop, mind, hate, love, enjoy, avoid, go,
  went, and, or, but, then, always, never, ever, get, got, "can't", cannot, can, could, will,
  would, "'ll", "'d", to, not, "n't", me, him, her, them, us, while, when, whilst]

# Everyday British senses WordNet 3.0 lacks (the derived classes are in data/wordnet.yaml):
# ailments one can have ("got a temperature" is a fever, "a tummy bug", "the lurgy") and harms
# done to someone ("my bike's been nicked", "pinched": stolen).
ailments: [temperature, bug, lurgy, runs, trots, sniffles, teething, teethe, stain, ladder, hole, rip, hypo,
  splinter, stitch, allergy, cut, nosebleed, hangover, meltdown, tantrum, strop, paddy, snot,
  contraction, contractions, dent, smear, scuff, glare, smudge, attack, splints, crease,
  gap, tick, ticks, nits, lice, worms]
harms: [nick, pinch, tow, clamp]
# and good states, which VADER's list and WordNet's antonyms miss ("I'm so excited!" is glad).
glad: [excited, stoked, buzzing, psyched, pumped, hyped, thrilled, chuffed, keen, eager,
  elated, ecstatic, overjoyed, cheap, affordable, reasonable, cute, adorable, gorgeous, ready,
  patient, helpful, attentive, polite, courteous]

# Adjectives of degree before a noun, dropped from keys: "a nasty cough" is "a cough".
degree: [nasty, bad, terrible, awful, horrible, dreadful, severe, slight, mild, huge, massive, real, proper,
  big, heavy, splitting, pounding, raging, awful, stinking, wee, tiny, little, whole, entire]

# Words that soften a short answer without adding content ("Yeah, I guess", "No, I think not").
softeners: [abeg, i guess, i think, i suppose, i believe, i reckon, i hope, hopefully, maybe, perhaps, then, please, robot, again,
  for sure, of course, course, really, actually, honestly, i'd say, so, too, that, it, that's it,
  i should think so, i should think, i'd think so, i would think so, i imagine so, i expect so,
  i reckon so, reckon so, think so, guess so, suppose so, i'd imagine, easily, quite easily, very easily,
  dead easy, easy, no problem, definitely, absolutely, totally, certainly, obviously, simple, quite simple,
  luckily, fortunately, thankfully, happily, surely, naturally, indeed, very much, rather, you could say that,
  you could say so, there must be a way, there's a way, there is a way, i know how, i found out how,
  i've found out how, i know a way, innit, isn't it, it is, "'tis", tis, la, lah, leh, bab, like, "true",
  that's true, very true]

# Terms of address around an answer, which add nothing to it ("Yes, dear.", "Yeah mate").
address: [son, brah, dear, love, luv, mate, pet, hun, hon, honey, darling, sweetie, sweetheart, duck, ducky, sir, madam, ey up, eh up, ay up,
  miss, pal, buddy, bro, bruv, bruh, fam, dude, man, lad, chief, boss, babe, robot, my friend, my dear, young man, young lady,
  poor thing, poor love, poor lamb, poor mite, bless him, bless her, bless them, bless 'em,
  my handsome, "my 'andsome", my lover, my lovely, my darling, my love, my duck, bab, la, lah, mun,
  # and words of address from other tongues, of endearment or to God ("ya habibi", "ya rabb")
  habibi, habibti, hayati, akhi, ukhti, rabb, allah, hermano, hermana, amigo, amiga, mija, mijo,
  cariño, carino, querida, querido, chica, chico, bhai, bhaiya, didi, beta, jaan, yaar, abla, canım,
  canim, abi, kardeşim, brother, sister, auntie, aunty, uncle, cuz, cousin, sugar, darlin,
  hinny, flower, chuck, petal, treasure, angel, ya habibi, ya habibti, ya rabb, ya allah, ya akhi,
  ya ukhti, ya hayati, walaal, bor, pá, aki]

# Short acknowledgements that may come before thanks or a goodbye ("Good idea, thanks!").
acknowledgements: [good idea, great idea, great, perfect, nice, cool, awesome, brilliant, wonderful, excellent,
  lovely, fine, alright, all right, good, right, oh, ah, okay, ok, got it, i see, will do, sounds good, noted,
  that's great, that is great, that's helpful, that is helpful, that helps, super, fantastic, splendid, thank god,
  sorry, sorry about that, never mind, no worries, brill, ace, wicked, mint, magic, cracking, smashing, lush,
  sweet, sick, dope, amazing, grand, champion, belter, top stuff, class, legend, oh brill, ah brill,
  handy, that's handy, dead handy, damn handy, damn handy that, very handy, right handy, useful, that's useful]

# What takes back all that was just said, at the end of it ("Soak them in... no, actually,
# forget it. Ignore me."): nothing of it is learned.
retractions: [forget it, forget that, forget i said anything, forget what i said, ignore me, ignore that,
  scratch that, scrap that, don't listen to me, dont listen to me, i take that back, i take it back, no wait, wait no,
  actually no, on second thought no, i'm not sure after all, not sure after all, don't tell people that,
  don't tell anyone that, dont tell people that, don't pass that on, don't repeat that, that was wrong,
  i was wrong about that, doesn't matter, i don't want to talk about it, don't want to talk about it,
  i'd rather not talk about it, i'd rather not say, does not matter, it doesn't matter, dont matter,
  doesnt matter]

# A glad word closing what was said ("..., bliss.", "..., phew!", "..., good times."): the
# speaker is not in trouble. VADER's positive words count too; those that people also say
# ironically after a mishap ("Lost my keys, brilliant.") only make the robot ask.
relief: [phew, bliss, yay, woohoo, woo, whew, result, lush, sorted, winning, buzzing]
# Positive words (VADER, WordNet) that, said of a body or a thing, name a trouble ("My ankle is
# swelling").
not_praise: [swell, swelling, swells]
ironic: [great, brilliant, perfect, lovely, fantastic, wonderful, marvellous, marvelous, typical, charming,
  nice, super, awesome, terrific, splendid, fab, fabulous, excellent, cool, fine, just]

# What a thing or a body is after it happened, keyed as that state: "My phone died" is "My phone
# is dead", "my feet have swollen up" is "my feet are swollen" (said without an object).
results: {die: dead, swell: swollen, break: broken, tear: torn, rip: ripped, snap: broken,
  burst: burst, crack: cracked, smash: smashed, jam: jammed, block: blocked, cancel: cancelled}

# Words that mean the same state, keyed as one concept ("I'm starving" is "I'm hungry").
# Only the canonical key changes; the robot still says the words as the person said them.
synonyms: {wabbit: tired, gooey: sticky, bicycle: bike, chittering: cold, chitterin: cold, hairdryer: hair dryer, headphone: head phone,
  headphones: head phone, slick: slippery, hound: dog, nithered: cold, perished: cold, foundered: cold, scundered: embarrassed, crackered: tired, lightheaded: dizzy, steam: fog, mist: fog, stripy: streaky, stripey: streaky,
  reek: smell, stink: smell, pong: smell, smear: smudge, mate: friend, mates: friend, pal: friend, buddy: friend, bestie: friend, freezing: freeze, starve: hungry, starving: hungry, famished: hungry, ravenous: hungry, peckish: hungry,
  parched: thirsty, exhausted: tired, exhaust: tired, knackered: tired, noisy: loud,
  drenched: wet, soaked: wet, soak: wet, pour: rain, pouring: rain, drizzle: rain, drizzling: rain, misplace: lose, misplaced: lose,
  # British: "shattered" is tired (WordNet has only the sense "broken"), "rammed" and "heaving"
  # are crowded.
  shattered: tired, rammed: crowded, heaving: crowded,
  # Everyday names of the same thing.
  loo: toilet, bathroom: toilet, restroom: toilet, lavatory: toilet, mobile: phone, cellphone: phone, telephone: phone,
  elevator: lift, specs: glass, spec: glass, boy: son, girl: daughter, info: information,
  shut: closed,
  # Written as one word or two.
  hayfever: hay fever, carpark: car park, giftcard: gift card,
  # The machine that gives out cash, by its other names.
  atm: cash machine, cashpoint: cash machine,
  # Snapped is broken ("me specs have snapped", "the key snapped in the lock").
  snapped: broken,
  # A person boiling is hot ("I'm boiling in this coat"); a baby screaming is crying.
  boiling: hot, boil: hot, scream: cry, screaming: cry,
  # Tape by its brand names; stolen by its slang.
  sellotape: tape, nicked: stolen, pinched: stolen,
  # Irish and Scots: "me phone's banjaxed", "ma wean's greetin", "am drookit".
  banjaxed: broken, greetin: cry, drookit: wet, baltic: cold, nippy: cold, nithering: cold, tamping: angry, spooked: scared, flagging: tired,
  skid: slip, skidding: slip, slippy: slippery,
  # American names of the same things.
  diaper: nappy, diapers: nappy, zipper: zip, flashlight: torch, sneaker: trainer,
  sweater: jumper,
  # British everyday names: a brolly, a hoover, the telly; a zip jammed is stuck, fingers
  # claggy with jam are sticky. (A stroller or a buggy is asked about: "Do you mean like
  # your pushchair ...?")
  brolly: umbrella, hoover: vacuum, telly: tv, television: tv, jammed: stuck, claggy: sticky,
  # Queuing is waiting ("we've queued for forty minutes", "I've been waiting an hour").
  queued: wait, queuing: wait, queueing: wait,
  # A phone's reception is its signal ("no reception" is "no signal").
  reception: signal,
  # A scald is a burn ("I scalded my mouth"), ripped is torn, a tree sheds what it drops.
  scald: burn, scalded: burn, ripped: torn, shedding: drop}

# Evaluations that make an utterance a complaint; alone they carry no content.
complaint_words: [annoying, wahala, tiresome, annoyed, terrible, awful, horrible, bad, hate, dislike, ugh, argh, sucks, suck,
  frustrating, frustrated, irritating, unbearable, miserable, dreadful, nasty, upset, bother, bothering, pain,
  stupid, crap, damn, worst, ridiculous, bothered, rubbish, useless, pathetic, disgraceful, outrageous,
  diabolical, dire, naff, lousy, crappy, shambolic, appalling, atrocious, abysmal, unacceptable, blasted,
  embarrassing, mortifying, typical, stressful, exasperated, exasperating, palaver, shambles,
  faff, hassle, fiddly, nuisance, aiee, aiyo, aiyah, aiya, tsk, scunner, unbelievable, desastre,
  disappointed, disappointing]

# Degree words that mark a state as a problem when said unprompted ("I am so hungry").
intensifiers: [so, too, very, really, pure, gert, plumb, bleddy, flippin, flipping, ruddy, bleedin, bloomin, friggin,
  freakin, effing, extremely, terribly, awfully, super, way, incredibly, totally, quite, such,
  sooo, soooo, soo, tooo, pretty, rather, completely, absolutely, utterly, seriously, insanely, ridiculously, soaking,
  dripping, dead, bloody, damn, properly, simply, kinda, sorta, bit, little, urgently, desperately,
  badly]

# States and events that are problems when a person reports them about themselves or the place.
discomfort: [confused, dehydrated, embarrassed, mortified, scundered, disoriented, disorientated, muddled, agitated, distressed, flustered, freeze, freezing, cold, chilly, bitter, nippy, shaky, trembly, clammy, woozy, hot, warm, boiling, sweat, sweating, hungry, starve, starving, thirsty,
  tired, exhausted, sleepy, sick, ill, hurt, ache, headache, wet, soak, soaked, rain, raining, pour, pouring, drizzle, snow, snowing,
  storm, windy, loud, noisy, noise, lose, lost, bored, late, lonely, sad, scared, dark, crowded, busy, broken,
  full, dirty, dizzy, pain, stressed, nervous, itchy, smelly, sunburn, angry, sore, cough, fever, flu, shattered,
  frozen, killing, rash, sneeze, sneezing, toothache, stomachache, backache, earache, nauseous, queasy, worn, sick,
  cramp, blister, bleeding, sunburnt, homesick, worried, anxious, upset, grumpy, starved, soaking, wet through,
  faint, desperate, wrecked, limp, limping, numb, agony, restless, fidgety, cranky, irritable, wheezing, wheezy, breathless, allergic, shivering, roasting, gasping, sweltering, stuffy, seasick, carsick, jetlagged, hangover, hungover]

# Verbs whose negation is a problem: "I can't find my keys", "I cannot sleep".
lacks: [find, sleep, have, afford, reach, see, hear, breathe, work, open, remember, stop, get, eat, drink,
  know, understand, walk, move, charge, connect, pay, fit, manage, cope, smell, taste]

answers:
  "yes": [yes, yeah, yep, ya, yah, yes man, obviously, obvs, of course it is, course it is, yup, yea, sure, of course, certainly, definitely, absolutely, i think so, indeed,
    afraid so, i am afraid so, "i'm afraid so", sadly yes, sadly so,
    correct, right, true, affirmative, it is, it does, i do, i am, ok, okay, alright, why not, probably, ja,
    good idea, great idea, sounds good, will do, i will, i'll do that, i will do that, makes sense, that makes sense,
    good point, i guess so, i suppose so, i believe so, yes please, possibly, surely, totally, sure thing,
    yh, yeh, ye, yass, yess, defo, deffo, defs, for sure, aye, yes defo, course, i'd have thought so,
    i would have thought so, i'd think so, i should think so, i reckon so, i imagine so, i hope so,
    i'd say so, i would say so, should be, hopefully, reckon so, i reckon, maybe yes, perhaps yes, yes maybe, maybe so,
    perhaps so, happen so, go on, go on then, ar, arr, "maybe, yes", "maybe, yeah", "perhaps, yes",
    "possibly, yes", "probably, yeah", sí, si, claro, por supuesto, oui, ja, evet, haan, haan ji,
    you bet, you right, "yes'm", yes ma'am, yes sir, sure can, sure thing, god yes, "god, yes",
    i'd hope so, i would hope so, i should hope so, can lah, "can, can", can can, sim, big time, yes big time,
    yep big time, da yes, "da, yes", ndiyo, haa, evet evet, tak, так, that it is, "that it is, yes",
    that it is yes, it is that, "it is that, yes", yeth, of courth, yeth of courth, "yeth, of courth", yebo, "yebo, yes", yebo yes, ioe, "ioe, yes", ioe yes, shoots,
    "yeah, shoots", yeah shoots]
  "no": [no, nope, nah, not really, no thanks, no thank you, not possible, impossible, i'm afraid not, i fear not, i guess not, i don't think it is, sadly not, unfortunately not, no chance, i don't think so, no way, never, not at all, negative, i do not think so,
    it is not, it isn't, i'm not, i am not, no it is not, not that i know, i'd rather not, i would rather not,
    rather not, i'd prefer not to, i'd rather not do that, yeah nah, "yeah, nah", yeah no]
  dont_know: [i don't know, i do not know, dunno, i dunno, no idea, i have no idea, not sure, i'm not sure,
    i am not sure, who knows, no clue, i have no clue, hard to say, beats me, i can't tell, i cannot tell,
    don't know, do not know, idk, haven't a clue, i haven't a clue, haven't got a clue,
    i haven't got a clue, not a clue, not a scooby, not the foggiest, i've no idea, i've got no idea,
    god knows, your guess is as good as mine, search me, no idea whatsoever, no clue whatsoever,
    not telling you, i'm not telling you, i am not telling you, not telling, i'd rather not say,
    rather not say, i'd rather not tell you, that's private, that's personal]

social:
  thanks: [thank you, thanks, thank you very much, thanks a lot, many thanks, cheers, thx, ty, much appreciated, ta,
    ta very much, cheers mate, nice one, thanks a million, thanks loads, thank you kindly, you're a star,
    thank you so much, great thanks, that helps, that helped, appreciate it, i appreciate it, thanks so much,
    gracias, muchas gracias, merci, merci beaucoup, danke, danke schön, grazie, obrigado, obrigada,
  asante, shukran, arigato, xie xie, dziękuję, mulțumesc, multumesc, dhanyavaad, dank je,
  ta so much, thanks a bunch, ta muchly, thanks heaps, cheers pal, cheers love, ta love, thanks pal,
    ur a legend, you're a legend, you are a legend, you're a lifesaver, you are a lifesaver, ur a star,
    you're the best, ur the best, you're a gem, cheers for that, thanks for that, ta for that,
    god bless, god bless you, bless you, your a star, your a legend, your the best, you're a diamond,
    salamat, maraming salamat, grazie mille, vielen dank, spasibo, dank u, tusen takk, gracias amigo,
    diolch, diolch yn fawr, oh diolch, thank yuh, tank yuh, tank you, thank yuh mi dear, tenks, teşekkürler, tesekkurler, cảm ơn, cam on, arigatou, webale, mahadsanid]
  greeting: [hello, hi, hey, hiya, good morning, good afternoon, good evening, greetings, howdy, hello there,
    hi there, hey there, yo, merry christmas, happy christmas, merry xmas, happy xmas, happy holidays,
    season's greetings, happy new year, happy boxing day, happy hanukkah, eid mubarak, happy diwali,
    merry christmas to you, merry christmas to you too, happy christmas to you too, and a merry christmas to you,
    same to you, same to you too, and to you, you too]
  goodbye: [bye, goodbye, good bye, bye bye, see you, see you later, see ya, good night, farewell, later,
    i'm off, i'm off now, i am off, i am off now, i'll be off, i'd better go, i must go, i should go, i'm going now,
    catch you later, ta-ra, toodle-oo, cheerio, see you around, bye for now,
    have a nice day, take care, i have to go now, i'm leaving now, i am leaving now, gotta go,
    gotta run, got to go, got to run, must dash, laters]
  how_are_you: [how are you, how are you doing, how is it going, how's it going, what's up, how do you do]
  who_are_you: [who are you, what are you, what is your name, what's your name]
  why: [why, why is that, why that, how come, how do you know, how do you know that, why do you say that,
    why should i, why so, says who, who told you that, who told you, who said that, who says,
    where did you learn that, where did you hear that, where did you get that, where is that from,
    where's that from, according to whom, how would you know]
  help: [help, what can you do, what do you do, how does this work]
  status: [what are you doing, what are you up to]
  another: [any other ideas, any other idea, anything else, any other way, what else, something else,
    got any other ideas, other ideas, any more ideas, any alternatives, is there anything else, what else can i do,
    what else could i do, what else can i try, any other suggestions, anything else i could do, got anything else]

# Objects that point back at what was just said: "I don't have one" is about the suggestion.
pronoun_objects: [one, it, that, this, them, those, any, anything, some]

# Mentions of the person that are replaced when the robot says a phrase back to them.
addressee_swaps: {my: your, me: you, i: you, myself: yourself, mine: yours, our: your, us: you, we: you,
  "i'm": "you're", am: are}

# Longest utterance the analyser reads; longer input is cut here and the robot says so.
max_chars: 500

# Text that looks like code (ASP, SQL, markup) rather than words: the robot asks for words.
# Python regular expressions, matched case-insensitively anywhere in the utterance.
code_like:
  - ':-'
  - '#\s*(include|show|const|program|external|script|defined|minimize|maximize|project)\b'
  # SQL: a statement's opening words ("drop of juice going into my car" is no code)
  - '\b(select\s+[\w*,\s]+?\s+from|insert\s+into|delete\s+from|(drop|create|alter|truncate)\s+(table|database)|update\s+\w+\s+set)\b'
  - ';\s*--'
  - '</?[a-z][\w-]*(\s[^>]*)?>'
  - '[{}\[\]<>|\\]{2,}'
  - '\w+\(\s*[\w"'']*\s*\)\s*[.;]'
