# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Sigrid teaches gardening gloves against poking wreath wire; Yaneisy gets it; a too-short wire does not"
description: >
  Wreath-making workshop. A Norwegian speaker teaches that the wire keeps poking her fingers, that
  her fingers are bleeding, and that one wears gardening gloves. On day 2 a Cuban says the metal
  wires keep stabbing her hands. On day 3 an Indonesian's wire is too short to go round the
  wreath, a near miss.
sessions:
  - speaker: Sigrid
    day: 1
    turns:
      - say: "Uff, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes, actually, there is."
        expect: {act: ask_problem}
      - say: "The wire keeps poking my fingers."
        expect: {act: ask_why}
      - say: "My fingers are bleeding."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "Wear gardening gloves."
        expect: {act: learned}
  - speaker: Yaneisy
    day: 2
    turns:
      - say: "Ay, these metal wires keep stabbing my hands, ouch!"
        expect: {act: suggest, matches: "glove"}
      - say: "Gracias, mi amor, thank you."
        expect: {act: welcome}
  - speaker: Wayan
    day: 3
    turns:
      - say: "The wire is too short, it cannot go round the whole wreath."
        expect: {not_act: suggest, not_matches: "glove"}
expect_knowledge:
  - {problem: "wire keeps poking my fingers", cause: "fingers are bleeding", solution: "wear gardening gloves"}
