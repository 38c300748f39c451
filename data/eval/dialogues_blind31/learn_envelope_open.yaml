# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Desislava teaches an envelope that won't stay shut, Kezia benefits"
description: "Greeting card shop on Christmas evening. Bulgarian learner teaches; a Kentish hop-picker's granddaughter paraphrases (glue useless, keeps popping open); an Afghan (Dari) learner sealed the envelope without the card, a different problem."
sessions:
  # day 1, greeting card shop: the teacher
  - speaker: "Desislava"
    day: 1
    turns:
      - say: "Oh, this is so stupid situation."
        expect: {act: ask_bothered}
      - say: "Yes, of course."
        expect: {act: ask_problem}
      - say: "The envelope will not stay closed."
        expect: {act: ask_why}
      - say: "The card will fall out in the post."
        expect: {act: ask_solvable}
      - say: "Yes, sure."
        expect: {act: ask_solution}
      - say: "With a piece of sticky tape on the flap."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Kezia"
    day: 2
    turns:
      - say: "The glue on this envelope's useless, it keeps popping open, and on Christmas night and all."
        expect: {act: suggest, matches: "tape"}
      - say: "Ah, ta ever so much."
        expect: {act: welcome}
  # day 3: a near miss (different problem: sealed without the card)
  - speaker: "Farid"
    day: 3
    turns:
      - say: "I closed the envelope but I forget to put the card inside."
        expect: {not_act: suggest, not_matches: "tape"}
expect_knowledge:
  - {problem: "envelope will not stay closed", cause: "card will fall out in the post", solution: "sticky tape on the flap"}
