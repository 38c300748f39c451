# Derived from Princeton WordNet 3.0 by tools/derive_lexicon.py; do not edit by hand.
# WordNet licence: data/WORDNET-LICENSE.

synonyms:
  angry: [angered, crabby, cross, enraged, furious, grouchy, grumpy, huffy, incensed, indignant, infuriated, irate, maddened, outraged]
  broken: [busted]
  cold: [arctic, chilly, frigid, frosty, glacial, icy, nippy, rimed, rimy]
  dizzy: [giddy, vertiginous, woozy]
  hungry: [famished, peckish, ravenous, starved]
  lonely: [solitary]
  lose: [mislay, misplace]
  loud: [blaring, blasting, deafening, earsplitting, thunderous, thundery]
  sad: [melancholic, melancholy]
  scared: [afraid, frightened]
  sick: [ill, nauseous, queasy]
  sweat: [perspire]
  tired: [blear, bleary, bushed, exhausted, fagged, fatigued, weary]
  wet: [damp, dampish, moist, sodden, soppy]
mishaps: [bang, botch, break, bump, bungle, burn, bust, choke, crack, crash, cut, damage, drop, faint, fall, forget, fray, fumble, hurt, injure, leak, lock, lose, mishandle, mislay, misplace, miss, ruin, rupture, scratch, slip, smash, spill, splash, splatter, splosh, spoil, sprain, stain, steal, sting, stumble, swoon, tear, trip, twist, wound, wreck, wrench]
wrong_states: [blocked, broke, broken, bust, canceled, cancelled, closed, crowded, damaged, dead, declined, defective, delayed, destroyed, dirty, down, faulty, flat, foul, full, ill, injured, itchy, jammed, lacerated, lame, late, locked, lost, mangled, messy, missing, overbooked, packed, ruined, sick, skint, slow, smelly, soiled, sticky, stinking, stolen, stuck, swollen, torn, unclean]
people: [amigo, aunt, auntie, baby, bairn, bambino, boss, boyfriend, brother, buddy, child, children, chum, colleague, comrade, confidant, cousin, crony, dad, daddy, daughter, family, father, fiance, fiancee, flatmate, friend, friends, girlfriend, godchild, gramps, gran, grandad, granddad, granddaddy, granddaughter, grandfather, grandma, grandmother, grandpa, grandparent, grandson, grannie, granny, helpmate, hubby, husband, infant, kid, kiddy, kids, kindergartener, kindergartner, mate, missus, mom, mommy, mother, mum, mummy, nan, nana, nanna, neighbor, neighbour, neonate, nephew, newborn, newlywed, niece, pal, parents, partner, preschooler, quadruplet, quintuplet, roomie, roommate, roomy, schoolfriend, sidekick, sister, son, sprog, stepchild, stepparent, teenager, toddler, tot, triplet, twin, uncle, wife, workfellow]
good_states: [acceptable, accommodating, adjuvant, affable, alright, amazing, amiable, amused, assistive, asymptomatic, awesome, beauteous, beautiful, blessed, blissful, bonnie, bonny, brilliant, chuffed, chummy, clean, cleanable, cleanly, comely, comfortable, comfy, comradely, cordial, corking, cosy, couthie, couthy, cozy, cracking, cured, dandy, delicious, delighted, delightful, dishy, diverted, dulcet, encouraged, enjoyable, entertained, excellent, exquisite, facilitative, facilitatory, fantastic, fine, fresh, friendly, fun, genial, glad, gladsome, glorious, good, goodish, gorgeous, grateful, gratified, gratifying, great, groovy, halcyon, handsome, happy, healed, helpful, homelike, homely, homey, homy, idyllic, immaculate, implemental, instrumental, laborsaving, laboursaving, laughing, lovely, matey, ministrant, neat, neighborly, neighbourly, nice, nifty, o.k., ok, okay, pally, peachy, perfect, picturesque, pleasant, pleased, pleasing, pleasurable, pretty, pristine, prosperous, pulchritudinous, quiescent, quiet, ravishing, recovered, reformative, reformatory, resplendent, riant, riskless, safe, satisfactory, scenic, scrubbed, sightly, smashing, snug, soothing, speckless, spic, spick, splendid, splendiferous, spotless, stabilising, stabilizing, steadying, stunning, subservient, super, superb, swell, symptomless, unhazardous, unhurt, unsoiled, unspotted, unstained, unsullied, untroubled, unused, washed, well, wonderful]
