# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A Texan teaches how to chill warm champagne fast; a Swedish learner benefits"
description: "Setting: wine shop. Day 1 Darlene (Texan) teaches, in the pattern of the background's first conversation: problem 'champagne warm', cause 'taste flat and sickly', solution 'wrap a wet tea towel round it and put it in the freezer'. Day 2 Astrid (Swedish learner) states the same problem in other words and must get the suggestion. Day 3 Pete (shopper) has a near miss (flat champagne, not warm champagne) and must not get it."
sessions:
  - speaker: "Darlene"
    day: 1
    turns:
      - say: "Well, shoot. Ain't this just my luck."
        expect: {act: ask_bothered}
      - say: "Yes ma'am, it sure is."
        expect: {act: ask_problem}
      - say: "My champagne's warm as bathwater."
        expect: {act: ask_why}
      - say: "It'll taste flat and kinda sickly at dinner."
        expect: {act: ask_solvable}
      - say: "Yep, reckon so."
        expect: {act: ask_solution}
      - say: "Wrap a wet tea towel round it and stick it in the freezer for twenty minutes."
        expect: {act: learned}
  - speaker: "Astrid"
    day: 2
    turns:
      - say: "The sparkling wine is not cold at all, it was lying in my car the whole day."
        expect: {act: suggest, matches: "tea towel|freezer"}
      - say: "Oh, tack, thank you very much."
        expect: {act: welcome}
  - speaker: "Pete"
    day: 3
    turns:
      - say: "My champagne's gone flat, it's been open since lunch."
        expect: {not_act: suggest, not_matches: "tea towel|freezer"}
expect_knowledge:
  - {problem: "champagne warm", cause: "taste flat and sickly", solution: "wrap a wet tea towel round it and put it in the freezer"}
