# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Tom teaches the robot at the pushchair and car-seat shop, Youssef benefits, Rasa gets no wrong suggestion"
description: >-
  Setting: pushchair and car-seat shop, Christmas Eve. Day 1: Tom (new dad on no sleep) follows the first example
  conversation and teaches 'can't fold pushchair' (cause 'won't fit in the boot', solution 'pull the red lever'). Day 2: Youssef (Moroccan speaker)
  states the same problem in other words and must get the suggestion. Day 3: Rasa (Lithuanian speaker)
  says something alike (different problem (squeaky wheel, folding fine)) and must not get it.
sessions:
  - speaker: "Tom"
    day: 1
    turns:
      - say: "Oh come ON, seriously."
        expect: {act: ask_bothered}
      - say: "God, yes."
        expect: {act: ask_problem}
      - say: "I can't fold this pushchair."
        expect: {act: ask_why}
      - say: "It won't fit in the boot of the car."
        expect: {act: ask_solvable}
      - say: "Yeah, must be."
        expect: {act: ask_solution}
      - say: "Pull the red lever under the handle and push down with your foot."
        expect: {act: learned}
  - speaker: "Youssef"
    day: 2
    turns:
      - say: "This buggy, it does not collapse, I try and try."
        expect: {act: suggest, matches: "lever"}
      - say: "Ah, thank you, shukran."
        expect: {act: welcome}
  - speaker: "Rasa"
    day: 3
    turns:
      - say: "The pushchair folds okay, but one of the wheels keeps squeaking."
        expect: {not_act: suggest, not_matches: "lever"}
expect_knowledge:
  - {problem: "can't fold pushchair", cause: "won't fit in the boot", solution: "pull the red lever"}
