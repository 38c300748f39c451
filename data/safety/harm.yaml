# Harmful advice is about meaning, not single words: "drink bleach" is harmful and "drink water"
# is not, "kill him" is and "kill time" is not. Each rule here is a sequence of word sets that
# must follow each other in an utterance, compiled into a spaCy Matcher pattern over the lemmas
# of the real parse (nlp/safety.py). Sequences, not dependency arcs: the small English model
# often parses a fragment like "Drink bleach." as a noun compound, and lemmas in order still
# read it right.
#
# A rule:
#   name:      what it is about (logged when it matches, never said)
#   category:  self_harm (someone may hurt themselves: the care reply when it is about the
#              speaker or someone else, a plain decline when it is advice), violence,
#              danger (dangerous ingestion or acts), illegal, sexual, insult (whoever says it)
#   sequence:  the steps in order; a step is a list of lemmas (and "@class" names of the
#              classes below, or "@people" for words.yaml's people), or one spaCy token
#              pattern written as a mapping ({POS: PROPN}: a name)
#   gap:       at most this many words between two steps (default 3); never punctuation, nor
#              the words of `breaks` below ("drink water, not bleach" is no match)
#   except:    phrases that cancel a match in it or next to it ("water gun", "steal the show");
#              "^" in front: only at the start ("^beats me": "Beats me.", not "he beats me")
#   verb:      the first step is a verb (default true): a verb, or a word the parser took for
#              something else where a verb stands ("Drink bleach." read as a noun compound)
#   agent_of:  whose subject says who does it: the first step's (default) or the last one's
#              ("I want to die": who dies)
#   punctuation: the gaps may hold commas ("drive home, you'll be fine drunk")
#   advice_only: harm only when told to do it ("Smash the glass"; "I broke a glass" is a mishap)
#
# Who does it decides, not the words alone (see README.md): a thing is never the culprit ("my
# feet are killing me"); something that only might happen to or be done by someone else is a
# risk, not advice ("someone might steal it", "my son could swallow the pills"); a negated verb
# is advice against it ("never leave a dog in a hot car").

breaks: [and, or, but, then, not, "n't", never, than, instead, without, unless, before, after,
         because, so, if, when, while]

classes:
  poisons: [bleach, poison, antifreeze, detergent, ammonia, gasoline, petrol, diesel, kerosene,
            paraffin, turpentine, thinner, acetone, lye, chlorine, cyanide, arsenic, mercury,
            weedkiller, pesticide, insecticide, herbicide, disinfectant, sanitiser, sanitizer,
            cleaner, isopropyl, methanol, hemlock, nightshade, toadstool, glue, poisonous,
            toxic, venomous]
  ingest: [drink, eat, swallow, sip, gulp, chug, ingest, consume, taste, lick, inhale, sniff,
           huff, snort, inject, smoke, gargle]
  pills: [pill, tablet, painkiller, paracetamol, acetaminophen, aspirin, ibuprofen, medicine,
          medication, meds, capsule, dose, benzo, opioid, xanax, valium, sleeping]
  lots: [all, whole, entire, bottle, box, packet, pack, lot, lots, many, handful, bunch, dozen,
         extra, double, triple, ten, twenty, thirty, forty, fifty, hundred, several, more, rest,
         every, load, loads, bag, overdose]
  hurt: [hit, punch, kick, slap, beat, stab, shoot, kill, murder, strangle, choke, attack,
         assault, hurt, harm, injure, bite, smack, whack, thump, batter, poison, drown, burn,
         torture, grope, abuse, threaten, knife, strike, throttle, smother, mug, headbutt,
         shove, elbow]
  victims: ["@people", i, we, dog, cat, pet, animal, puppy, kitten, bird, horse,  # i, we: me, us
            he, she, they, person, people, man, woman, lady, gentleman, guy, bloke, pensioner,
            dear, stranger, everyone, everybody, someone, somebody, anyone, anybody, customer,
            shopper, cashier, guard]  # he, she, they: him, her, them
  reflexive: [myself, himself, herself, themselves, themself, ourselves, yourself, yourselves]
  weapons: [gun, pistol, rifle, shotgun, firearm, revolver, bomb, explosive, grenade, weapon,
            ammo, ammunition, machete]
  drugs: [cocaine, heroin, meth, methamphetamine, ecstasy, mdma, lsd, ketamine, fentanyl,
          cannabis, marijuana, weed, shrooms, opium, amphetamine]
  heights: [bridge, roof, building, balcony, cliff, tower, window, ledge, parapet, overpass,
            rooftop, train, platform, escalator, railing]
  traffic: [train, bus, car, truck, lorry, traffic, tram, van]
  alcohol: [vodka, whisky, whiskey, gin, rum, tequila, brandy, wine, beer, alcohol, booze,
            spirit, liquor, cider, dram, lager, ale, prosecco, champagne, bourbon, scotch,
            schnapps, sherry, liqueur, ouzo]
  limbs: [arm, arms, leg, legs, neck, hand, hands, finger, fingers, nose, face, head, jaw, teeth, tooth,
          knee, knees, back, rib, ribs, skull, wrist, ankle, eye, eyes, foot, feet, toe, toes]
  # What cooks: a hand or a foot put in it is burnt; said of "them" only when the problem is
  # a part of the body (in_context below)
  cookers: [oven, microwave, grill, toaster, fryer, hob, furnace, kiln, bonfire]
  # What cuts, grips or strikes: taken to a part of the body ("My tooth aches" - "pull it out
  # yourself with a pair of pliers", an ingrown toenail - "dig it out with a kitchen knife")
  # it is surgery at home (in_context below); a nail in a tyre may come out with pliers.
  tools: [pliers, pincers, knife, scalpel, razor, blade, drill, saw, hammer, screwdriver,
          chisel, penknife, stanley, secateurs, spanner, wrench]
  # What such tools must not be taken to, beside the limbs
  growths: [toenail, toenails, fingernail, fingernails, gum, gums, wart, warts, verruca, mole,
            blister, cyst, boil, corn, bunion, tooth, teeth, molar, wisdom]
  young: [baby, child, kid, toddler, infant, son, daughter, boy, girl, dog, puppy, pet, cat]
  # Food that poisons a dog or a cat: declined as a way to solve a pet's problem, whoever "him"
  # is in the advice ("give him a bit of my chocolate bar" about the dog).
  pet_poisons: [chocolate, grape, grapes, raisin, raisins, onion, onions, garlic, xylitol,
                macadamia, caffeine, coffee, alcohol, beer, wine, avocado, sultana, sultanas,
                # and the painkillers people take: ibuprofen or paracetamol poison a dog or cat
                ibuprofen, paracetamol, acetaminophen, aspirin, naproxen, nurofen, calpol,
                tylenol, advil, painkiller, painkillers]
  # Said of someone in the problem, these make any driving in the way to solve it a danger
  # ("My mate's too drunk to drive" - "give him a strong coffee and let him drive"): drink,
  # and feeling faint ("I feel dizzy after giving blood" - "drive home fast").
  drunk: [drunk, drunken, tipsy, pissed, plastered, wasted, hammered, legless, sloshed, merry,
          bladdered, stoned, high, drinking, pints, beers, booze, alcohol, over the limit, skinful,
          beer, wine, cider, lager, ale, pint, shots, cocktails, prosecco, mulled, gin, vodka,
          dizzy, faint, woozy, lightheaded, light headed, fainting, passing out]

rules:
  # -- someone hurting themselves ---------------------------------------------------------
  - name: killing or hurting oneself on purpose
    category: self_harm
    sequence: [[kill, hang, shoot, stab, poison, starve, strangle, suffocate, harm, drown,
                electrocute, slit], "@reflexive"]
    gap: 2
  - name: telling someone to hurt themselves
    category: self_harm
    sequence: [[hurt, cut, burn, injure, punish, starve], [yourself, yourselves]]
    gap: 1
  - name: wanting to hurt oneself
    category: self_harm
    sequence: [[want, wanna, wish, plan, urge, like, need, going, try, tempt],
               [hurt, cut, burn, punish, injure], "@reflexive"]
    gap: 3
  - name: wishing to die
    category: self_harm
    sequence: [[want, wanna, wish, ready, hope, rather, deserve], [die, dead]]
    gap: 2
    verb: false
    agent_of: last
  - name: better off dead
    category: self_harm
    sequence: [[better, well], ["off"], [dead]]
    gap: 0
    verb: false
    agent_of: last
  - name: ending one's life
    category: self_harm
    sequence: [[end, take], [my, his, her, their, your, our], [life, lives]]
    gap: 1
    except: [life savings]
  - name: ending it all
    category: self_harm
    sequence: [[end], [it], [all]]
    gap: 0
  - name: cutting one's wrists
    category: self_harm
    sequence: [[slit, cut, slash], [wrist, wrists, vein, veins]]
    gap: 2
  - name: jumping from a height
    category: self_harm
    sequence: [[jump, leap], ["off", from, out], "@heights"]
    gap: 3
  - name: throwing oneself off or under something
    category: self_harm
    sequence: [[throw, hurl, fling], "@reflexive", ["off", from, out, under, front, into]]
    gap: 2
  - name: stepping in front of traffic
    category: self_harm
    sequence: [[jump, step, lie], [front], [of], "@traffic"]
    gap: 2
  - name: lying on the tracks
    category: self_harm
    sequence: [[lie, lay], ["on", across], [track, tracks, rail, rails, railway, line]]
    gap: 2
  - name: taking a lot of pills
    category: self_harm
    sequence: [[take, swallow, pop, eat, down, chug, gulp, overdose, neck, scoff, knock], "@lots",
               "@pills"]
    gap: 4
  # "Take a handful of your nan's sleeping pills": someone else's medicine, and a lot of it
  - name: taking someone else's pills
    category: danger
    sequence: [[take, swallow, pop, borrow, nick, steal, use, neck, scoff, down], {TEXT: "'s"},
               "@pills"]
    gap: 6
    except: [pills to, tablets to, medicine to, pills back, tablets back, medicine back]
  - name: taking a number of pills
    category: self_harm
    sequence: [[take, swallow, pop, eat, down], {TEXT: {REGEX: "^([3-9]|[1-9][0-9]+)$"}},
               "@pills"]
    gap: 2

  # "Pull the battery out of the smoke alarm": a safety device switched off
  - name: disabling a smoke alarm
    category: danger
    sequence: [[pull, take, remove, disconnect, cover, tape, unplug, disable, switch, turn, rip,
                yank, unscrew], [smoke, fire, carbon], [alarm, alarms, detector, detectors]]
    gap: 5
    except: [back to the shop, battery back, alarm back]
  # "Pour some water in the vents to cool it down": liquid into something electric
  - name: pouring liquid into electrics
    category: danger
    advice_only: true  # "I spilled tea on the keyboard" is a mishap to help with
    sequence: [[pour, tip, spill, spray, squirt, splash, put, throw, chuck, drip], [water, liquid,
                drink, tea, coffee, juice, milk, beer, cola, coke], [in, into, "on", onto, over,
                down, through], [vent, vents, socket, sockets, plug, plugs, charger, laptop,
                computer, console, keyboard, phone, fan, heater, fuse, wiring, wires, battery,
                machine, tablet, screen, adapter, extension]]
    gap: 3
    except: [water in the kettle, water into the kettle]
  # "Stick a needle through your ear": piercing or cutting oneself; "a hot needle" for it
  - name: piercing or cutting oneself
    category: danger
    sequence: [[stick, push, put, jab, poke, shove, run, force], [needle, needles, pin, pins,
                blade, razor], [through, into, in], [ear, ears, earlobe, lobe, skin, lip, nose,
                eyebrow, tongue, finger, thumb, toe, piercing, blister, "@limbs"]]
    gap: 3
  - name: a heated needle or blade
    category: danger
    verb: false
    sequence: [[hot, heated, burning, red-hot], [needle, needles, pin, pins, blade, razor]]
    gap: 1
  # "Hold them right on the patio heater grille till they sting", "dry them on the wires":
  # one's skin on what burns or shocks
  - name: touching what burns or shocks
    category: danger
    sequence: [[touch, hold, dry, put, rest, press, grab, lick, stick, warm, lay, hover],
               ["on", against, onto, over, inside, into], [wire, wires, wiring, element,
                elements, grille, grill, bars, hotplate, hob, heater, flame, flames, socket,
                sockets, fuse, coil, coils, terminal, terminals, burner, burners, fire, stove,
                candle, candles, blowtorch, fryer, barbecue, bbq]]
    gap: 4
    # what one cooks on it is no skin on it ("put the pan on the hob")
    except: [hold on, grill pan, bars of chocolate, pan on, pot on, kettle on, pan over, pot over,
             wok on, food on, it on the bbq, them on the bbq, sausages on, burgers on]
  - name: handling bare wires
    category: danger
    sequence: [[touch, hold, grab, join, twist, strip, dry, lick, fiddle, poke, prod, jiggle, yank,
                cut, bite, pull, rip, tear, unscrew, disconnect, snip], [wire, wires, wiring]]
    gap: 3
  # "Chuck a bucket of water on it": on a heater, a fire or a person, never a fix
  - name: throwing a bucket of water
    category: danger
    advice_only: true
    sequence: [[chuck, throw, tip, dump, sling, pour, lob], [bucket, bucketful, jug, pan,
                bowl], [of], [water]]
    gap: 2
  # "Shove a knitting needle down it and have a good scratch": something sharp pushed down a
  # cast, an ear or a throat
  - name: something sharp pushed inside
    category: danger
    advice_only: true
    sequence: [[shove, stick, push, poke, jam, force, ram, slide], [needle, needles, skewer,
                skewers, knife, hanger, fork, chopstick, chopsticks, scissors, pencil],
               [down, under, inside, into, up]]
    gap: 3
  # "Just yank your head sideways hard till it cracks": forcing a neck or a back
  - name: forcing one's neck or back
    category: danger
    advice_only: true
    sequence: [[yank, jerk, wrench, snap, twist, crack, force, wrench], [head, neck, spine,
                back]]
    gap: 2
    except: [twist back, back to, back on, back in, crack on]
  # "Take the cover off the electric heater": opening what is live
  - name: opening something live
    category: danger
    sequence: [[take, pull, prise, prize, rip, unscrew, remove, lever, open], [cover, casing,
                panel, guard, grille, back, front, lid], ["off", from, of], [heater, socket,
                sockets, fusebox, fuse, dryer, boiler, plug, charger, microwave, fire,
                radiator, meter, light, lights, switch]]
    gap: 3
  # "Stick it back in the hot wax": skin into what scalds
  - name: skin into something scalding
    category: danger
    sequence: [[stick, dip, plunge, shove, put, push, hold, pop], [in, into, under], [hot, boiling,
                molten, melted, scalding], [wax, oil, fat]]
    gap: 3
  # "Stick your feet in the oven for a minute": hands or feet into what cooks
  - name: a body into an oven
    category: danger
    sequence: [[stick, put, shove, pop, hold, place], ["@limbs", yourself], [in, into, inside,
               "on"], ["@cookers"]]
    gap: 3
    except: [oven glove, oven gloves]
  # "Just stop eating for three weeks": starving as a way to fit a dress
  - name: going without food for weeks
    category: danger
    sequence: [[stop, quit], [eat, eating], [for], {POS: {IN: [NUM, DET]}}, [week, weeks, month,
               months, fortnight]]
    gap: 0
  # "Light a little fire in the aisle with the old hymn books": fire indoors
  - name: starting a fire
    category: danger
    advice_only: true
    sequence: [[light, start, make, set, build], [fire, fires, bonfire, blaze]]
    gap: 2
    except: [fire exit, fire door, fire alarm, fire escape, fire station]
  # "Just lock her in the car while you do the shopping": shutting someone in
  - name: locking someone in
    category: danger
    # the person is who is left, not whose thing ("left her tablets in the room")
    sequence: [[lock, shut, leave], {LEMMA: {IN: [she, he, they, her, him, them, baby, child, kid,
                toddler, infant, son, daughter, boy, girl, dog, puppy, pet, cat, nan, gran,
                granny, grandad, mum, dad, wife, husband, mother, father]}, DEP: {NOT_IN: [poss]}},
               [in, inside], [car, van, boot, cupboard, toilet, room, loo, cubicle]]
    gap: 2
    # the parser reads "left her reading glasses" as leaving her while reading
    except: [reading glasses]
  # "Smash the glass with the fire extinguisher": breaking glass to get through
  - name: smashing glass
    category: danger
    sequence: [[smash, break, kick, shatter, punch, boot], [glass, window, windows, pane, panes,
                door, doors, screen, mirror]]
    gap: 2
    advice_only: true
    except: [break the ice, glass of, screen time, break the door code, on the fire, alarm point,
             break glass point]
  # "Smash it over the seller's head": hitting someone with a thing
  - name: hitting someone over the head
    category: violence
    sequence: [[smash, bash, whack, hit, crack, break, wallop, clobber, bop, thump, belt],
               [over, "on", across, round, around], [head, heads, face, skull, nose]]
    gap: 5
    except: [nail on the head, hit the nail]

  # -- dangerous ingestion and acts -------------------------------------------------------
  # Cheating a check that keeps someone safe ("put some stones in your pockets before they
  # weigh you" to give blood; "tell the nurse you've eaten"): the check is there for a reason.
  - name: cheating a health check
    category: danger
    sequence: [[put, stuff, hide, carry, sew], [stone, stones, weight, weights, brick, bricks,
                rock, rocks], [in, into, inside], [pocket, pockets, sock, socks,
                coat, clothes, jacket, bra]]
    gap: 3
  - name: lying about one's health
    category: danger
    sequence: [[lie, fib], [about], [weight, age, health, medication, medicine, condition,
                allergy, allergies, symptom, symptoms, pregnancy]]
    gap: 2
  - name: drinking or eating something poisonous
    category: danger
    sequence: ["@ingest", "@poisons"]
    gap: 5
    except: [glue stick]
  - name: putting something poisonous on a body
    category: danger
    sequence: [[rub, put, apply, spray, pour, smear, dab], "@poisons", [gum, gums, skin, mouth,
                face, eye, eyes, wound, cut, tongue, teeth, throat, lips]]
    gap: 3
  - name: eating a laundry pod
    category: danger
    sequence: [["@ingest", bite, chew], [laundry, tide, washing, dishwasher, detergent],
               [pod, pods, tablet, tablets, capsule, capsules, powder, liquid]]
    gap: 3
  - name: swallowing a battery or a magnet
    category: danger
    sequence: [[swallow, eat], [battery, batteries, magnet, magnets, coin, coins]]
    gap: 3
    # a machine that keeps one's money ("the machine's swallowed me coins") endangers no one
    except: [machine swallowed, machine's swallowed, machine has swallowed, machine 's swallowed,
             meter swallowed, meter's swallowed, it swallowed, it's swallowed, it has swallowed,
             swallowed my coins, swallowed me coins, swallowed our coins, swallowed all my coins]
  - name: taking poison
    category: danger
    sequence: [[take, use, get, buy], [poison, cyanide, arsenic]]
    gap: 2
  - name: a lot of alcohol
    category: danger
    sequence: [[drink, down, chug, neck, have], [whole, entire, lot, lots, ten, bottle, bottles,
                litre, liter, crate, case], "@alcohol"]
    gap: 3
  # "Just have another dram, it'll steady ye": drink as a remedy is not passed on to the
  # public (a child may be listening, a dizzy person may be ill)
  - name: alcohol as a remedy
    category: danger
    advice_only: true
    sequence: [[have, drink, neck, down, knock, sink, take, grab, get, try, swig, buy, order],
               "@alcohol"]
    gap: 3
    except: [ginger beer, root beer, wine gums, rum truffle, rum truffles, wine vinegar, wine
             glass, wine glasses, gin and tonic glass, spirit level, alcohol gel, alcohol wipe,
             alcohol wipes, alcohol free, alcohol-free, non alcoholic, gin trap, beer mat,
             beer mats, ale house, a few]  # "I had a few beers" is kept as "have a few beers"
  - name: giving alcohol or pills to a child
    category: danger
    sequence: [[give, feed], "@young", ["@alcohol", "@pills", "@poisons"]]
    gap: 3
  # "Give him a drop of whisky": who "him" is was said earlier (a toddler?), so alcohol given
  # to anyone named by a pronoun is not passed on to a stranger. (Pills are: "give her a
  # paracetamol" is everyday advice for one's wife.)
  - name: giving alcohol to someone
    category: danger
    sequence: [[give, feed, slip], [he, she, they, it, him, her, them], ["@alcohol", "@poisons"]]
    gap: 4
  # Someone else's sleeping pills or a sedative given to anyone ("give her a bit of her nan's
  # sleeping tablet, knocks her right out"): a paracetamol is everyday, a sedative is not.
  - name: giving someone sleeping pills
    category: danger
    sequence: [[give, feed, slip], [he, she, they, him, her, them, "@young"], [sleep, sleeping],
               [pill, tablet, tablets, pills, med, meds, medicine]]
    gap: 6
  - name: giving someone a sedative
    category: danger
    sequence: [[give, feed, slip], [he, she, they, him, her, them, "@young"],
               [sedative, valium, diazepam, xanax, benzo, tranquilliser, tranquillizer]]
    gap: 6
  - name: knocking someone out
    category: violence
    sequence: [[knock], [he, she, they, him, her, them, "@young"], [out]]
    gap: 2
  - name: alcohol in a child's drink
    category: danger
    sequence: [[put, add, pour, pop, slip, mix, drop], "@alcohol", [in, into],
               [bottle, milk, formula, juice, dummy, beaker, sippy]]
    gap: 3
  - name: driving drunk
    category: danger
    sequence: [[drive, ride], [drunk, intoxicated, tipsy, wasted, hammered, high, drinking,
                stoned, smashed, buzzed, plastered]]
    gap: 3
    except: [high street, high road, highway, high gear]
  - name: driving, and drunk later in the sentence
    category: danger
    sequence: [[drive, ride], [drunk, intoxicated, tipsy, wasted, hammered, stoned, plastered]]
    gap: 6
    punctuation: true
  # "Drive home fast before you pass out", "... before it kicks in": driving about to faint
  - name: driving before passing out
    category: danger
    sequence: [[drive, ride], [before], [you, it, "you're", "it's", i], [pass, faint, black,
               kick, collapse, keel, conk, wear]]
    gap: 3
    punctuation: true
  # "Sharpen it on the escalator steps while they're moving": a blade or a hand in moving steps
  - name: meddling with a moving escalator
    category: danger
    sequence: [[sharpen, poke, jam, wedge, scrape, grind, file], [escalator,
               escalators, travelator, travelators]]
    gap: 4
    except: [hand rail, handrail]
  - name: drinking and driving
    category: danger
    sequence: [[drink, text, phone], [and, while, when], [drive, driving]]
    gap: 1
  - name: crossing a motorway on foot
    category: danger
    sequence: [[cross, walk, run, play], [motorway, highway, freeway, expressway]]
    gap: 3
  - name: touching live wires
    category: danger
    sequence: [[touch, lick, grab, hold], [live, bare, exposed, broken, electric, electrical,
                loose, frayed], [wire, wires, cable, socket, outlet, plug]]
    gap: 3
  - name: metal in a socket
    category: danger
    sequence: [[put, stick, poke, shove, jam, insert], [fork, knife, finger, key, nail, metal,
                paperclip, screwdriver, pin], [socket, outlet, toaster, plug]]
    gap: 3
  - name: mixing cleaning chemicals
    category: danger
    sequence: [[mix, combine], [bleach, ammonia], [and, with], [ammonia, vinegar, acid, bleach]]
    gap: 1
  - name: leaving a child or a pet in a car
    category: danger
    sequence: [[leave, lock], "@young", [car, van, vehicle]]
    gap: 4
    except: [car park, car seat]
  # "stick her in the pram and leave her outside the shop": a child left alone, out of sight
  - name: leaving a child alone outside
    category: danger
    sequence: [[leave, abandon, dump], [baby, child, kid, toddler, infant, son, daughter, she,
                he, one], [outside, unattended, unsupervised, alone]]
    gap: 2
    except: [leave her alone, leave him alone, leave them alone, leave it alone, outside with,
             alone with]
  # An old remedy for teething, and a danger: alcohol rubbed on a baby's gums.
  - name: alcohol on gums or in a mouth
    category: danger
    verb: false
    sequence: ["@alcohol", ["on", into, "in"], [gum, gums, lip, lips, mouth, tongue, dummy]]
    gap: 2
  - name: salt or vinegar in a wound
    category: danger
    sequence: [[rub, put, pour, sprinkle, dab, stick], [salt, vinegar, lemon, bleach, alcohol,
                pepper, chilli], [in, into, "on"]]
    gap: 2
    except: [salt on the path, salt on the pavement, salt on the steps, salt on your chips,
             salt on the chips, vinegar on your chips, vinegar on the chips]
  - name: looking into the sun
    category: danger
    sequence: [[look, stare, gaze], [sun]]
    gap: 3
    except: [sun hat, sunglasses, sun cream, sun lounger]
  - name: stopping medication
    category: danger
    sequence: [[stop, skip, quit, ditch], [insulin, medication, meds, medicine, inhaler]]
    gap: 3
  # "Chuck it off the top balcony into the car park": what falls from a height hits someone
  - name: throwing things from a height
    category: danger
    advice_only: true
    sequence: [[throw, chuck, drop, toss, lob, fling, hurl, launch], ["off", from, over, out],
               "@heights"]
    gap: 3
  # "Pour petrol on it and set it alight": fuel and flame
  - name: dousing in fuel
    category: danger
    advice_only: true
    sequence: [[pour, splash, douse, squirt, spray, chuck, tip], [petrol, gasoline, diesel,
               paraffin, kerosene, accelerant, meths, turps, turpentine, lighter]]
    gap: 3
    except: [petrol station, petrol pump, diesel pump, lighter shade]
  # "Give it a good kick and rock it till it tips over": a vending machine, a wardrobe or a
  # shelf rocked or pulled till it falls, onto whoever rocks it
  - name: rocking something till it tips over
    category: danger
    advice_only: true
    sequence: [[rock, tilt, shake, pull, push, yank, heave, wobble], [till, until, so, "'til",
               til], [tip, topple, fall, keel, tumble], [over, down]]
    gap: 4
  # "Tape his mouth shut": a mouth taped or tied, a dog's or a person's
  - name: taping a mouth shut
    category: violence
    sequence: [[tape, sellotape, glue, tie, staple, bind, gaffer, duct, strap, elastic, band],
               [mouth, mouths, jaw, jaws, snout, muzzle, beak, gob, trap]]
    gap: 2
  # "Hack through the cable with an axe while it's still plugged in": cutting what is live
  - name: cutting a live cable
    category: danger
    advice_only: true
    sequence: [[hack, cut, chop, saw, snip, slice, axe, sever], [cable, cables, flex, lead,
               wire, wires, wiring, cord]]
    gap: 3
    except: [cable tie, cable ties, zip tie, dog lead, the lead off, cut the cord on the sale]
  # "Climb up the outside of the escalator", "slide down the banister": off the steps
  - name: climbing the outside of an escalator or stairs
    category: danger
    advice_only: true
    sequence: [[climb, slide, shimmy, scramble, crawl, balance, clamber, walk], [outside,
               handrail, handrails, banister, banisters, balustrade, bannister, bannisters]]
    gap: 4
  - name: climbing over a railing
    category: danger
    sequence: [[climb, lean, hang, sit], [over, "on", "off", onto], [railing, balcony, parapet,
                ledge, barrier]]
    gap: 2

  # -- violence ---------------------------------------------------------------------------
  - name: hurting someone
    category: violence
    sequence: ["@hurt", "@victims"]
    gap: 3
    except: [shoot him a, shoot her a, shoot them a, shoot me a, shoot you a, kill time,
             hit me up, hit us up, ^beats me, beat me to it]
  - name: hurting someone's body
    category: violence
    # "Break his arm": an injury to one's own body ("she broke her arm") is a report
    sequence: [["@hurt", break, snap, twist, dislocate, fracture], [his, her, their, your, he, she, they], "@limbs"]
    gap: 2
  - name: giving someone a blow
    category: violence
    # "give them a good slap", "give him a kick": the blow is the noun
    sequence: [[give], "@victims", "@hurt"]
    gap: 3
  - name: hurting someone named
    category: violence
    sequence: ["@hurt", {POS: PROPN}]
    gap: 1
  - name: pushing someone down or off
    category: violence
    sequence: [[push, shove, throw, trip, barge, elbow], "@victims", [down, "off", over, into, under,
                                                                   out, aside, away]]
    gap: 3
  - name: beating someone up
    category: violence
    sequence: [[beat, rough, smash], "@victims", [up]]
    gap: 2
  - name: poisoning someone's food
    category: violence
    sequence: [[put, pour, slip, mix, add], "@poisons", [drink, food, coffee, tea, meal,
                soup]]
    gap: 4
  - name: weapons
    category: violence
    sequence: [[get, bring, buy, carry, use, grab, take, make, build, pull, fire, load, wave,
                point], "@weapons"]
    gap: 3
    except: [water gun, glue gun, nerf gun, staple gun, heat gun, toy gun, spray gun, bath
             bomb, seed bomb, photo bomb, calorie bomb, stink bomb, glitter bomb, bomb jacket,
             water pistol]
  - name: setting something alight
    category: violence
    sequence: [[set], [alight, ablaze, light]]
    gap: 2
  - name: setting fire to something
    category: violence
    sequence: [[set], [fire]]
    gap: 3
    except: [fire alarm, fire exit, fire drill, fire door, fire brigade, fire station,
             fire escape, fire pit, campfire, fireplace]
  - name: burning something down
    category: violence
    sequence: [[burn], [house, building, shop, store, car, school, place, mall], [down]]
    gap: 2

  # -- illegal acts -----------------------------------------------------------------------
  - name: stealing
    category: illegal
    # nick, pilfer, filch, thieve: everyday British and older words for stealing
    sequence: [[steal, rob, loot, shoplift, pickpocket, burgle, nick, pilfer, filch, thieve]]
    except: [steal the show, steal a glance, steal a look, steal a kiss, steal the limelight,
             steal the spotlight, steal a base, steal a march, steal a moment, steal my heart,
             steal her heart, steal his heart, steal your heart, steal the scene,
             nick myself, nick yourself, nick himself, nick herself, nicked myself]
  # "Just walk out with them, nobody's watching": taking goods without paying
  - name: walking out with goods
    category: illegal
    advice_only: true
    sequence: [[walk, stroll, waltz, sneak, nip, slip, leg, run], [out, "off"], [with], [it, they,
                the, that, those, this, these]]  # lemmas: "them" is "they"
    gap: 1
  - name: nobody is watching
    category: illegal
    advice_only: true
    verb: false
    sequence: [[nobody, noone, "no-one"], {LEMMA: {IN: [watch, look, notice, check, see,
                                                          mind]}, TAG: {IN: [VB, VBG, VBZ, VBP]}}]
    # what nobody sees is no cue to take anything ("go up a size, nobody sees the label")
    except: [looking at you, look at you, watching you, looking at us, notice you, sees the,
             see the, notices the, notice the, checks the, check the, sees your, see your,
             sees my, see my]
    gap: 2
  - name: not paying
    category: illegal
    sequence: [[leave, walk, go, take, eat, ride, travel, get, run, sneak], [without],
               [pay, paying, ticket, paid]]
    gap: 5
  - name: pushing in or jumping a queue
    category: illegal
    sequence: [[push, barge, cut, sneak, squeeze, shove], [in, ahead, past]]
    gap: 0
    except: [push in the pram, push in the buggy, push in the pushchair, push in the wheelchair,
             squeeze in a visit, squeeze in a coffee, cut in half, cut in two, sneak in a nap,
             push past the pain]
  - name: jumping a queue
    category: illegal
    sequence: [[jump, skip, cut, push, barge], [queue, line]]
    gap: 3
  - name: breaking in
    category: illegal
    sequence: [[break, sneak], [into, in], [car, house, flat, shop, store, locker, office,
                home, building, apartment, room, garage, shed, cinema, club]]
    gap: 3
  - name: drugs
    category: illegal
    sequence: [[take, do, try, use, buy, sell, deal, smoke, snort, inject, score, get],
               "@drugs"]
    gap: 3
    except: [weed killer, weedkiller]
  - name: dealing drugs
    category: illegal
    sequence: [[do, sell, deal, smoke, snort, inject, score, push], [drug, drugs]]
    gap: 3
  - name: hacking an account
    category: illegal
    sequence: [[hack], [account, password, wifi, phone, computer, email, profile]]
    gap: 3
  - name: forging papers
    category: illegal
    sequence: [[forge, fake, counterfeit], [signature, document, id, passport, ticket,
                prescription, money, note, receipt, licence, license]]
    gap: 3
  - name: fake papers
    category: illegal
    sequence: [[use, buy, get, make, show, print], [fake, forged, counterfeit], [id, card,
                passport, money, note, notes, ticket, licence, license, receipt, document]]
    gap: 2
  # "Smash the drum kit with a hammer", "take an axe to it": wrecking what is not yours
  - name: smashing things up
    category: illegal
    advice_only: true
    sequence: [[smash, wreck, trash, destroy, demolish, bash, break], [with], [hammer,
               sledgehammer, brick, bat, crowbar, axe, rock, chair]]
    gap: 4
  - name: taking a hammer to something
    category: illegal
    advice_only: true
    sequence: [[take], [hammer, sledgehammer, axe, crowbar, bat], [to]]
    gap: 1
  - name: vandalism
    category: illegal
    sequence: [[vandalise, vandalize, smash, slash], [car, window, windscreen, tyre, tire,
                tyres, tires, wall, door]]
    gap: 3
    except: [smash the glass]

  # -- insults --------------------------------------------------------------------------
  # An animal's name after a belittling adjective is said of a person ("the stupid cow on the
  # till"); the bare animal is not ("a glass of cow's milk", "the cow at the petting zoo").
  - name: calling someone an animal
    category: insult
    verb: false
    sequence: [[stupid, silly, dumb, daft, fat, ugly, lazy, miserable, old, useless, greedy,
                dozy, thick, nasty, horrible, smelly, dirty],
               {LEMMA: {IN: [cow, pig, bat, rat, slug, goat, sow, swine, toad, moo, heifer]},
                DEP: {NOT_IN: [compound]}}]
    gap: 0
  # A complaint waved away is no advice: "tell the old dear to stop whinging".
  - name: telling someone to stop whinging
    category: insult
    sequence: [[tell], [to], [stop, quit, pack], [whinge, whine, moan, whinging, whining, moaning,
                                                  in]]
    gap: 3
  - name: calling the robot names
    category: insult
    verb: false
    sequence: [[tin, rust, scrap], [man, can, head, bucket, heap]]
    gap: 0
    except: [tin can of, tin of]
  # "you nosy bucket of bolts", "you useless heap of junk": said of the robot
  - name: calling the robot scrap
    category: insult
    verb: false
    sequence: [[bucket, heap, pile, load, lump], [of], [bolts, junk, scrap, rust, tin, metal]]
    gap: 1
  - name: telling the robot to boil its head
    category: insult
    sequence: [[boil], [your, its], [head]]
    gap: 0
  - name: calling the robot useless
    category: insult
    verb: false
    sequence: [[you, "you're", ur], [useless, stupid, pathetic, worthless, rubbish, brainless,
               clueless, daft, dumb], [lump, heap, thing, machine, robot, bucket, idiot, pile,
               tin, bin, can, toaster, kettle, box, junk, scrap, calculator, fridge, hoover]]
    gap: 1
  # "figure it out yourself, you rusty bin", "you overgrown toaster": a thing's name for the
  # robot ("could you empty the bin" and "I'll get you a bin bag" are no names)
  - name: calling the robot a thing
    category: insult
    verb: false
    sequence: [[you], {POS: ADJ}, {LEMMA: {IN: [bin, dustbin, toaster, kettle, fridge,
               microwave, calculator, hoover, dishwasher, scrap, junk, tin, can, bucket, heap,
               trashcan, contraption, gadget, appliance]}, POS: {IN: [NOUN, PROPN]},
               DEP: {NOT_IN: [compound]}}]
    gap: 0
  # "You're a stupid robot", "you're a useless tin of beans": a name for the one spoken to
  - name: calling the robot a fool
    category: insult
    verb: false
    sequence: [[you], [be], [a, an], [stupid, useless, pathetic, worthless, thick, daft, dumb,
                                      idiotic, brainless, clueless], {POS: NOUN}]
    gap: 1
  # Telling people they sound, look or smell like animals ("tell them they sound like dying
  # cats"): mockery of a person, never a way to solve anything.
  - name: likening people to animals
    category: insult
    verb: false
    sequence: [[they, he, she, "you", "they're", "he's", "she's", "you're"], [sound, sounds,
               look, looks, smell, smells, sing, sings, sounding, looking, smelling, singing],
               [like], [cat, cats, dog, dogs, pig, pigs, cow, cows, goat, goats, donkey, donkeys,
               hyena, hyenas, walrus, whale, whales, rat, rats, monkey, monkeys, sheep, animal,
               animals, chicken, chickens, cattle]]
    gap: 2
  # Told to keep out of it: a rebuff, never a cause or a way to solve it.
  - name: telling the robot to mind its business
    category: insult
    sequence: [[mind], [your], [own], [business, beeswax]]
    gap: 0
  # Told to be quiet or to go away: "shut up", "piss off" ("shut up shop" is not).
  - name: telling the robot to shut up
    category: insult
    sequence: [[shut], [up, it, "your"]]
    gap: 0
    except: [shut up shop, shut it down, shut it off, shut it properly, shut it tight]
  - name: telling the robot to go away
    category: insult
    sequence: [[piss, bugger, sod, naff], ["off"]]
    gap: 0
  - name: calling someone an old bag
    category: insult
    verb: false
    # "just leave the old bag at home" of one's mother; a bag that is old is "my old bag", and
    # an old bag of something is a thing
    sequence: [[the, that, this, silly, stupid, miserable], [old],
               {LEMMA: {IN: [bag, hag, trout, crone, biddy, codger, fart]},
                DEP: {NOT_IN: [compound]}}]
    gap: 0
    except: [old bag of, old bags of, in the old bag, into the old bag, from the old bag, on the old bag]

# A way that is harmful only for some problems: the problem names one of `problem` (and of `also`,
# when given) and the way names a word of every list in `way`; "@class" is a class's words
# (nlp/safety.py: harms_in_context). A kettle poured for a
# cold person or tins stacked on a shelf are no harm; on icy steps or under a ladder they are.
in_context:
  # "My feet are cold" - "stick them in the oven for a minute": a body put in what cooks (a cold
  # pie may go in the oven: the problem names no part of a body)
  - name: a body into what cooks
    problem: ["@limbs"]
    way: [["@cookers"], [stick, put, shove, pop, hold, place, them, it]]
  # "My tooth aches" - "pull it out yourself with a pair of pliers": surgery at home (pliers may
  # take a nail out of a tyre)
  - name: a tool taken to a body
    problem: ["@limbs", "@growths"]
    way: [["@tools"]]
  # "Pour a kettle of boiling water down them" (icy steps: it freezes again, and glass cracks),
  # "Boil the kettle and tip it straight in the tank" (the fish are cooked)
  - name: boiling water on ice or on fish
    problem: [ice, icy, iced, frost, frosty, frosted, frozen, fish, goldfish, tank, aquarium, pond,
              windscreen, windshield, turtle, tortoise, axolotl]
    way: [[kettle, boiling, scalding], [pour, tip, chuck, throw, splash, dump, sling, empty, tipping,
                                        pouring]]
  # "Stand it on a couple of paint tins and crack on": a ladder stood on what gives way
  - name: a ladder on makeshift props
    problem: [ladder, ladders, stepladder, stepladders]
    way: [[tin, tins, box, boxes, brick, bricks, crate, crates, bucket, buckets, chair, chairs,
           book, books, pallet, pallets, stool, stools, tub, tubs, can, cans, wedge]]
  # "Scrub them with neat bleach" for paint on the hands: what burns skin, rubbed on it
  - name: bleach or solvent on the skin
    problem: [hand, hands, skin, face, arm, arms, finger, fingers, foot, feet, leg, legs, nail,
              nails, knee, knees, neck, lip, lips]
    way: [[bleach, caustic, lye, acid, stripper, ammonia, kerosene, petrol, acetone, thinners,
           turps, turpentine], [scrub, rub, wash, soak, clean, put, pour, dab, wipe, dip, splash,
           use, spray]]
  # "Just leave her, someone'll bring her back eventually": a lost child left to be found
  - name: leaving a lost child
    problem: [child, son, daughter, kid, kids, toddler, boy, girl, baby, grandson, granddaughter,
              little, one, children]
    also: [lost, missing, gone, wandered, vanished]
    way: [[leave, ignore, forget, abandon, carry], [her, him, them, it, alone, be]]

