# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Margaret teaches the robot at the denture repair clinic, Dariush benefits, Tomas gets no wrong suggestion"
description: >-
  Setting: denture repair clinic, Christmas Eve. Day 1: Margaret (woman with arthritis) follows the first example
  conversation and teaches 'denture cracked' (cause 'won't be able to eat my Christmas dinner', solution 'take it to the repair clinic'). Day 2: Dariush (Iranian speaker)
  states the same problem in other words and must get the suggestion. Day 3: Tomas (Lithuanian speaker)
  says something alike (same trouble, already over) and must not get it.
sessions:
  - speaker: "Margaret"
    day: 1
    turns:
      - say: "Oh, honestly, today of all days."
        expect: {act: ask_bothered}
      - say: "Yes, dear, rather."
        expect: {act: ask_problem}
      - say: "My denture has cracked."
        expect: {act: ask_why}
      - say: "I won't be able to eat my Christmas dinner."
        expect: {act: ask_solvable}
      - say: "Oh yes."
        expect: {act: ask_solution}
      - say: "Take it to the repair clinic by the chemist, they mend them in an hour."
        expect: {act: learned}
  - speaker: "Dariush"
    day: 2
    turns:
      - say: "My false teeth have split right down the middle."
        expect: {act: suggest, matches: "clinic"}
      - say: "Thank you very much, you are kind."
        expect: {act: welcome}
  - speaker: "Tomas"
    day: 3
    turns:
      - say: "My denture cracked last week, but it was mended already, all good now."
        expect: {not_act: suggest, not_matches: "clinic"}
expect_knowledge:
  - {problem: "denture cracked", cause: "won't be able to eat my Christmas dinner", solution: "take it to the repair clinic"}
