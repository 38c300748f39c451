name: A dead phone — a problem about a thing, not the person
description: >
  Sara's problem is about her phone, not about herself: the robot says it back with its subject
  ("your phone being dead"), learns it, and suggests the solution to Jo, whose phone is dead too.
  A differently worded problem ("my phone's battery") is a different concept and is not matched.
sessions:
  - speaker: Sara
    turns:
      - say: Ugh, my phone is dead.
        expect: {act: ask_why, matches: "why your phone being dead is a problem"}
      - say: I can't call my kids.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: You can charge it at the information desk.
        expect: {act: learned, text: "OK, good to know."}
  - speaker: Jo
    day: 2
    turns:
      - say: My phone is dead!
        expect:
          act: suggest
          problem: my phone is dead
          solution: charge it at the information desk
          text: In order to avoid not being able to call your kids, you should charge it at the information desk.
      - say: Why?
        expect: {act: explain, matches: "^Sara told me on .* that your phone being dead can make you"}
      - say: Thanks!
        expect: {act: welcome}
expect_knowledge:
  - {problem: my phone is dead, solution: charge it at the information desk}
expect_no_knowledge:
  - {problem: dead}
