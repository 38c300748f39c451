# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Department-store lift queue: massive queue, use the goods lift"
description: "Ray (wheelchair user) teaches that the massive lift queue makes him late and staff let you use the goods lift behind the restaurant; Beata (Polish speaker) finds the queue for the lift very long; Sam (anxious) is bothered by the queue at the tills."
sessions:
  - speaker: Ray
    day: 1
    turns:
      - say: "Honestly, this is ridiculous."
        expect: {act: ask_bothered}
      - say: "Yes, it is."
        expect: {act: ask_problem}
      - say: "The queue for the lift is massive."
        expect: {act: ask_why}
      - say: "I'll be late for my appointment upstairs."
        expect: {act: ask_solvable}
      - say: "I think so, yes."
        expect: {act: ask_solution}
      - say: "Use the goods lift behind the restaurant, the staff will let you in."
        expect: {act: learned}
  - speaker: Beata
    day: 2
    turns:
      - say: "The queue for lift is very long."
        expect: {act: suggest, matches: "goods lift"}
      - say: "Thank you, very kind."
        expect: {act: welcome}
  - speaker: Sam
    day: 3
    turns:
      - say: "Sorry, um, the queue at the tills is massive and I'm getting a bit panicky."
        expect: {not_act: suggest, not_matches: "goods lift"}
expect_knowledge:
  - {problem: "queue for the lift is massive", cause: "late for my appointment", solution: "use the goods lift behind the restaurant"}
