name: "Anika teaches the robot about a dead car charger; Tom gets the suggestion; Lou's charger is already fixed"
description: >
  Blind suite (written 24 December 2026). Electric car charging. Day 2 says "level 2" in digits,
  "charging point" and "juice"; day 3 is the same trouble already over.
sessions:
  - speaker: Anika
    day: 1
    turns:
      - say: "This is really frustrating."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The car charger on level two is not working."
        expect: {act: ask_why}
      - say: "My car won't have enough charge to get home."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By using the rapid chargers on the ground floor."
        expect: {act: learned}
  - speaker: Tom
    day: 2
    turns:
      - say: "hiya"
        expect: {act: chat}
      - say: "the charging point up on level 2 is dead, not a drop of juice going into my car"
        expect: {act: suggest, matches: "rapid|ground floor"}
      - say: "nice one, thanks"
        expect: {act: welcome}
  - speaker: Lou
    day: 3
    turns:
      - say: "the charger on level two was broken this morning but they've fixed it now"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "use the rapid chargers on the ground floor"}
