# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Wool shop: a question back instead of a solution is not learned"
description: "Dorothy (elderly) says her knitting keeps unravelling; asked how to solve it she asks the robot a question back. Nothing may be learned and Amélie (French speaker) gets no suggestion."
sessions:
  - speaker: Dorothy
    day: 1
    turns:
      - say: "Oh, bother."
        expect: {act: ask_bothered}
      - say: "Yes, dear."
        expect: {act: ask_problem}
      - say: "My knitting keeps unravelling."
        expect: {act: ask_why}
      - say: "I'll never finish my grandson's jumper in time for Christmas."
        expect: {act: ask_solvable}
      - say: "Oh, I should think so."
        expect: {act: ask_solution}
      - say: "Why are you asking me? Aren't you supposed to know?"
        expect: {not_act: learned}
  - speaker: Amélie
    day: 2
    turns:
      - say: "My knitting, it keeps unravelling all the time."
        expect: {not_act: suggest, not_matches: "supposed to know"}
expect_no_knowledge:
  - {problem: "knitting keeps unravelling", solution: "why are you asking me"}
