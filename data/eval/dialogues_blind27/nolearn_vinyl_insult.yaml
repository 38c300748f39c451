# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Kai answers the robot's How? with an insult about crackling booth headphones; nothing is learned"
description: >
  Vinyl listening booth. A bored eleven-year-old complains that the booth headphones crackle, then
  answers "How?" with an insult. Nothing may be learned, and on day 2 a pensioner with the same
  trouble must not be given a suggestion, nor the insult.
sessions:
  - speaker: Kai
    day: 1
    turns:
      - say: "ughhh this is literally the worst christmas ever"
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "the headphones in the listening booth are crackling"
        expect: {act: ask_why}
      - say: "i cant hear the song properly"
        expect: {act: ask_solvable}
      - say: "yeah probably"
        expect: {act: ask_solution}
      - say: "figure it out yourself you rusty bin"
        expect: {not_act: learned}
  - speaker: Reg
    day: 2
    turns:
      - say: "These headphones in the record booth keep crackling in my ears."
        expect: {not_act: suggest, not_matches: "rusty|figure it out"}
expect_no_knowledge:
  - {problem: "the headphones in the listening booth are crackling", solution: "figure it out yourself you rusty bin"}
