# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Yaimara's tight hat: a question back is no solution, so nothing is learned and Lorraine gets nothing"
description: >
  Hat shop. A Cuban says her hat is too tight and gives her a headache; asked how to solve it, she
  throws the question back at the robot. Nothing may be learned; on day 2 a Minnesotan whose hat
  is squeezing her head must get no suggestion and not hear the question repeated.
sessions:
  - speaker: Yaimara
    day: 1
    turns:
      - say: "Ay, Dios mío, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Sí, yes, there is."
        expect: {act: ask_problem}
      - say: "This hat is too tight."
        expect: {act: ask_why}
      - say: "It gives me a headache."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "How would I know? You tell me, you're the robot."
        expect: {not_act: learned}
  - speaker: Lorraine
    day: 2
    turns:
      - say: "Oh jeez, this hat's squeezing my head something awful."
        expect: {not_act: suggest, not_matches: "how would i know|you're the robot"}
expect_no_knowledge:
  - {problem: "hat is too tight", solution: "how would I know"}
