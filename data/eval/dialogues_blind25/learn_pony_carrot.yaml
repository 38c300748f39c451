# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "June teaches the robot at the pony rides in the car park, Martín benefits, Hamid gets no wrong suggestion"
description: >-
  Setting: pony rides in the car park, Christmas Eve. Day 1: June (Appalachian grandmother) follows the first example
  conversation and teaches 'pony won't budge' (cause 'grandbaby won't get her ride', solution 'give him a piece of carrot'). Day 2: Martín (Argentinian speaker)
  states the same problem in other words and must get the suggestion. Day 3: Hamid (Iranian speaker)
  says something alike (same trouble, already over) and must not get it.
sessions:
  - speaker: "June"
    day: 1
    turns:
      - say: "Well, I declare, if that don't beat all."
        expect: {act: ask_bothered}
      - say: "Yes'm, it surely is, sugar."
        expect: {act: ask_problem}
      - say: "That pony won't budge an inch."
        expect: {act: ask_why}
      - say: "My grandbaby won't get her ride before they close up."
        expect: {act: ask_solvable}
      - say: "Oh, I reckon so."
        expect: {act: ask_solution}
      - say: "Give him a little piece of carrot."
        expect: {act: learned}
  - speaker: "Martín"
    day: 2
    turns:
      - say: "The pony is refusing to walk, che, he just stands there like a statue."
        expect: {act: suggest, matches: "carrot"}
      - say: "Ah, genial, thank you!"
        expect: {act: welcome}
  - speaker: "Hamid"
    day: 3
    turns:
      - say: "The pony did not want to walk before, but now he is walking fine with my son on him."
        expect: {not_act: suggest, not_matches: "carrot"}
expect_knowledge:
  - {problem: "pony won't budge", cause: "grandbaby won't get her ride", solution: "give him a piece of carrot"}
