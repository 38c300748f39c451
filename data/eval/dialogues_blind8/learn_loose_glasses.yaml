name: "Mr Pemberton teaches the robot about loose spectacles; Jayden gets the suggestion; Maureen left hers at home"
description: >
  Blind suite (written 24 December 2026). Optician. The teacher is an older, formal speaker;
  the day 2 speaker is a teenager who says it his own way. Day 3 is a different glasses problem
  (left at home), which tightening screws cannot solve.
sessions:
  - speaker: Mr Pemberton
    day: 1
    turns:
      - say: "I must say, this is most annoying."
        expect: {act: ask_bothered}
      - say: "Yes, I'm afraid so."
        expect: {act: ask_problem}
      - say: "My spectacles are loose."
        expect: {act: ask_why}
      - say: "They will fall off and break."
        expect: {act: ask_solvable}
      - say: "Yes, I believe so."
        expect: {act: ask_solution}
      - say: "By asking the optician to tighten the screws."
        expect: {act: learned}
  - speaker: Jayden
    day: 2
    turns:
      - say: "my glasses keep sliding off my face every time i look down, its so annoying"
        expect: {act: suggest, matches: "optician|tighten"}
      - say: "ah sick, cheers"
        expect: {act: welcome}
  - speaker: Maureen
    day: 3
    turns:
      - say: "I've left my glasses at home and I can't read the menu in the cafe"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "ask the optician to tighten the screws"}
