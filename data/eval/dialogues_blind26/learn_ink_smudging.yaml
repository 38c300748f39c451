# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Mei Ling teaches blotting smudging ink; Catalina gets it; dried-up ink does not"
description: >
  Calligraphy and engraving stall. A Malaysian speaker teaches that smudging ink makes her
  letters look messy and that one blots it with blotting paper. On day 2 a Chilean says the
  writing smears whenever her hand touches the paper. On day 3 a Bulgarian's pen has dried up,
  a near miss about the ink.
sessions:
  - speaker: Mei Ling
    day: 1
    turns:
      - say: "Aiyo, so irritating lah."
        expect: {act: ask_bothered}
      - say: "Yes lah, got."
        expect: {act: ask_problem}
      - say: "The ink is smudging."
        expect: {act: ask_why}
      - say: "My letters look messy."
        expect: {act: ask_solvable}
      - say: "Can, can."
        expect: {act: ask_solution}
      - say: "Blot it with blotting paper."
        expect: {act: learned}
  - speaker: Catalina
    day: 2
    turns:
      - say: "The writing smears every time my hand touches the paper, po."
        expect: {act: suggest, matches: "blot"}
      - say: "Gracias, thank you so much."
        expect: {act: welcome}
  - speaker: Dimitar
    day: 3
    turns:
      - say: "The ink has dried up inside my pen, nothing comes out."
        expect: {not_act: suggest, not_matches: "blot"}
expect_knowledge:
  - {problem: "ink is smudging", cause: "letters look messy", solution: "blot it with blotting paper"}
