# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Chloe (bride-to-be on her hen day) teaches gardening gloves against holly; Ted benefits"
description: "Setting: wreath-making class. Day 1 Chloe (bride-to-be) teaches the problem, its cause and a solution; day 2 Ted (farmer) says the same problem in other words and must be offered the solution; day 3 Rachel (deaf, types short sentences) says something alike (near miss: leaves falling off, not pricked fingers) and must not be offered it."
sessions:
  - speaker: "Chloe"
    day: 1
    turns:
      - say: "Ugh, trust this to happen on my hen do!"
        expect: {act: ask_bothered}
      - say: "Yes! Totally."
        expect: {act: ask_problem}
      - say: "I keep pricking my fingers on the holly."
        expect: {act: ask_why}
      - say: "My fingers will be all scratched up for the wedding photos on Saturday."
        expect: {act: ask_solvable}
      - say: "Yeah, I reckon."
        expect: {act: ask_solution}
      - say: "Wear the gardening gloves from the box by the door."
        expect: {act: learned}
  - speaker: "Ted"
    day: 2
    turns:
      - say: "This blessed holly keeps jabbing me in the fingers, worse than the hedges back home."
        expect: {act: suggest, matches: "glove"}
      - say: "Grand, thank you kindly."
        expect: {act: welcome}
  - speaker: "Rachel"
    day: 3
    turns:
      - say: "Holly leaves keep falling off my wreath."
        expect: {not_act: suggest, not_matches: "glove"}
expect_knowledge:
  - {problem: "pricking fingers on the holly", cause: "fingers scratched for the wedding photos", solution: "wear the gardening gloves"}
