# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Putri teaches pushing bubbles out of a screen protector with a card; Ingrid gets it; a cracked protector does not"
description: >
  Phone-case and screen-protector kiosk. An Indonesian learner of English teaches that bubbles
  under a screen protector mean she cannot see the screen clearly, and that one pushes them out
  with a card. On day 2 a Norwegian speaker says air is stuck under the plastic film on his phone.
  On day 3 a cracked screen protector is a near miss.
sessions:
  - speaker: Putri
    day: 1
    turns:
      - say: "Aduh, so annoying, this one."
        expect: {act: ask_bothered}
      - say: "Yes, there is."
        expect: {act: ask_problem}
      - say: "My screen protector has bubbles."
        expect: {act: ask_why}
      - say: "I cannot see the screen clearly."
        expect: {act: ask_solvable}
      - say: "Yes, can."
        expect: {act: ask_solution}
      - say: "Push the bubbles out with a card."
        expect: {act: learned}
  - speaker: Ingrid
    day: 2
    turns:
      - say: "There is air stuck under the plastic film on my phone."
        expect: {act: suggest, matches: "card"}
      - say: "Takk, thank you, that is clever."
        expect: {act: welcome}
  - speaker: Milagros
    day: 3
    turns:
      - say: "My screen protector is cracked in the corner, it has a long line."
        expect: {not_act: suggest, not_matches: "card"}
expect_knowledge:
  - {problem: "screen protector has bubbles", cause: "cannot see the screen clearly", solution: "push the bubbles out with a card"}
