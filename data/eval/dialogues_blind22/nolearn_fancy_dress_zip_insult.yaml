# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Javier (Spanish) answers with an insult about a stuck zip; nothing is learned, Morag gets no suggestion"
description: "Setting: fancy dress costume shop. Day 1 Javier (Spanish) gets as far as the question how to solve it, then answers with no solution (insult); the robot must not learn it. Day 2 Morag (Glaswegian) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Javier"
    day: 1
    turns:
      - say: "Ay, Dios mio, what a day."
        expect: {act: ask_bothered}
      - say: "Yes, there is something."
        expect: {act: ask_problem}
      - say: "The zip of this elf costume is stuck, I cannot take it off."
        expect: {act: ask_why}
      - say: "I cannot try the other costume and the shop is closing soon."
        expect: {act: ask_solvable}
      - say: "Maybe, yes."
        expect: {act: ask_solution}
      - say: "Figure it out yourself, you useless lump of scrap."
        expect: {not_act: learned}
  - speaker: "Morag"
    day: 2
    turns:
      - say: "The zip on this costume's jammed solid, I cannae get oot of it."
        expect: {not_act: suggest, not_matches: "scrap|figure it out"}
expect_no_knowledge:
  - {problem: "zip stuck", solution: "figure it out yourself"}
