# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Gwen at the carol concert answers with a question back; nothing is learned"
description: >
  Gwen can't see the singers over all the heads and will miss her granddaughter's solo; asked how to
  solve it, she only asks the robot a question back. A question is not a solution, and next day Raj,
  who can't see the carol singers either, must not get a suggestion.
sessions:
  - speaker: Gwen
    day: 1
    turns:
      - say: "Oh, honestly, what a carry-on."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I can't see the singers over all these heads."
        expect: {act: ask_why}
      - say: "I'll miss my granddaughter's solo."
        expect: {act: ask_solvable}
      - say: "Yes, there must be a way."
        expect: {act: ask_solution}
      - say: "Why are you asking me? Aren't you supposed to know?"
        expect: {not_act: learned}
  - speaker: Raj
    day: 2
    turns:
      - say: "I can't see the carol singers, there are too many people in front of me."
        expect: {not_act: suggest, not_matches: "supposed to know"}
expect_no_knowledge:
  - {problem: "can't see the singers", solution: "why are you asking me"}
