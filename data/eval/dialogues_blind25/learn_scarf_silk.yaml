# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Aino teaches the robot at the scarf stall, Chamari benefits, Miguel gets no wrong suggestion"
description: >-
  Setting: scarf stall, Christmas Eve. Day 1: Aino (Finnish speaker) follows the first example
  conversation and teaches 'wool scarf makes neck itchy' (cause 'scratching all evening', solution 'wear a silk scarf under it'). Day 2: Chamari (Sri Lankan speaker)
  states the same problem in other words and must get the suggestion. Day 3: Miguel (Colombian speaker)
  says something alike (different problem (slides off, not itchy)) and must not get it.
sessions:
  - speaker: "Aino"
    day: 1
    turns:
      - say: "Hmm. This is not so nice."
        expect: {act: ask_bothered}
      - say: "Well, yes, actually."
        expect: {act: ask_problem}
      - say: "This wool scarf makes my neck itchy."
        expect: {act: ask_why}
      - say: "I will be scratching all evening."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "Wear a thin silk scarf under it."
        expect: {act: learned}
  - speaker: "Chamari"
    day: 2
    turns:
      - say: "The scarf is so prickly, it is scratching my neck all the time."
        expect: {act: suggest, matches: "silk"}
      - say: "Thank you, very kind."
        expect: {act: welcome}
  - speaker: "Miguel"
    day: 3
    turns:
      - say: "My scarf keeps sliding off my neck when I walk."
        expect: {not_act: suggest, not_matches: "silk"}
expect_knowledge:
  - {problem: "wool scarf makes neck itchy", cause: "scratching all evening", solution: "wear a silk scarf under it"}
