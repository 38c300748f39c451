# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Alfie gives no real solution (non-answer) for sweet bag has split at the pick and mix sweets; nothing is learned"
description: "Setting: pick and mix sweets. Alfie (child of eight) runs the learning dialogue up to the question how to solve it, then answers with a non-answer, which must not be learned. On day 2 Kylie (Australian) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Alfie"
    turns:
      - say: "This is so unfair!"
        expect: {act: ask_bothered}
      - say: "Yeah!"
        expect: {act: ask_problem}
      - say: "My sweet bag has split open."
        expect: {act: ask_why}
      - say: "The sweets are falling out everywhere."
        expect: {act: ask_solvable}
      - say: "Yeah, maybe."
        expect: {act: ask_solution}
      - say: "I dunno. I don't know."
        expect: {not_act: learned}
  - speaker: "Kylie"
    day: 2
    turns:
      - say: "Ah no, me pick and mix bag's ripped right down the side."
        expect: {not_act: suggest, not_matches: "dunno"}
expect_no_knowledge:
  - {problem: "sweet bag has split", solution: "I don't know"}
