# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Ingrid teaches a frozen tablet screen, Tyler's locked-up tablet benefits"
description: "Tablet and smartwatch counter. Norwegian learner teaches; a Californian paraphrases (locked up, won't respond); an Ethiopian learner's cracked screen is a different problem."
sessions:
  # day 1, tablet and smartwatch counter: the teacher
  - speaker: "Ingrid"
    day: 1
    turns:
      - say: "Uff. This is so irritating, really."
        expect: {act: ask_bothered}
      - say: "Ja, yes, it is."
        expect: {act: ask_problem}
      - say: "My tablet screen is frozen."
        expect: {act: ask_why}
      - say: "I cannot show my boarding pass at the airport."
        expect: {act: ask_solvable}
      - say: "Yes, surely."
        expect: {act: ask_solution}
      - say: "You hold the power button down for ten seconds."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Tyler"
    day: 2
    turns:
      - say: "Dude, my tablet's totally locked up, the screen won't respond to anything I tap."
        expect: {act: suggest, matches: "power"}
      - say: "Oh sweet, thanks man!"
        expect: {act: welcome}
  # day 3: a near miss (different problem: cracked, not frozen)
  - speaker: "Dawit"
    day: 3
    turns:
      - say: "My tablet screen is cracked, I dropped it on the floor."
        expect: {not_act: suggest, not_matches: "power"}
expect_knowledge:
  - {problem: "tablet screen is frozen", cause: "cannot show my boarding pass", solution: "hold the power button down"}
