name: "Linda teaches the robot about a lost receipt; Ewan gets the suggestion; Jo has the receipt but the desk is shut"
description: >
  Blind suite (written 24 December 2026). Christmas returns desk. Day 2 never says "lost";
  day 3 mentions the receipt and the returns desk, but the trouble is a closed desk.
sessions:
  - speaker: Linda
    day: 1
    turns:
      - say: "This is so frustrating."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I've lost the receipt for this jumper."
        expect: {act: ask_why}
      - say: "I can't return it."
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By asking the returns desk to look it up on your bank card."
        expect: {act: learned}
  - speaker: Ewan
    day: 2
    turns:
      - say: "I can't find the receipt for these trainers anywhere, I've turned my bag inside out"
        expect: {act: suggest, matches: "returns desk|bank card"}
      - say: "cheers, thanks"
        expect: {act: welcome}
  - speaker: Jo
    day: 3
    turns:
      - say: "I've got my receipt right here but the returns desk is shut"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "ask the returns desk to look it up on your bank card"}
