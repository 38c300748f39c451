# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Edna at lost property has no idea how to solve it; nothing is learned"
description: >
  Elderly Edna has lost her scarf somewhere in the centre and her neck will get cold on the bus; she
  thinks it can be solved but, asked how, hasn't the foggiest. A non-answer must not be learned, and
  next day Ryan, who can't find his scarf, must not get a suggestion.
sessions:
  - speaker: Edna
    day: 1
    turns:
      - say: "Oh, I'm in a right state."
        expect: {act: ask_bothered}
      - say: "Yes, love."
        expect: {act: ask_problem}
      - say: "I've lost my scarf somewhere in the centre."
        expect: {act: ask_why}
      - say: "My neck will get cold on the bus."
        expect: {act: ask_solvable}
      - say: "Yes, I expect so."
        expect: {act: ask_solution}
      - say: "Ooh, I haven't the foggiest, to be honest."
        expect: {not_act: learned}
  - speaker: Ryan
    day: 2
    turns:
      - say: "I can't find my scarf, I must have dropped it somewhere."
        expect: {not_act: suggest, not_matches: "foggiest"}
expect_no_knowledge:
  - {problem: "lost my scarf", solution: "haven't the foggiest"}
