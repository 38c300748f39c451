# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Valentina's jammed coffee grinder: a joke is no solution, so nothing is learned and Nurul gets nothing"
description: >
  Tea and coffee merchant. A Chilean says the coffee grinder is jammed and she can't grind her
  beans, then jokes that one should chew the beans like a goat. Nothing may be learned; on day 2
  a Malaysian whose grinding machine is stuck must get no suggestion and no goat.
sessions:
  - speaker: Valentina
    day: 1
    turns:
      - say: "Ay, qué lata, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Sí, yes."
        expect: {act: ask_problem}
      - say: "The coffee grinder is jammed."
        expect: {act: ask_why}
      - say: "I can't grind my beans."
        expect: {act: ask_solvable}
      - say: "Yes, sure."
        expect: {act: ask_solution}
      - say: "Just chew the beans yourself, like a goat, ha ha."
        expect: {not_act: learned}
  - speaker: Nurul
    day: 2
    turns:
      - say: "The grinding machine is stuck lah, nothing comes out."
        expect: {not_act: suggest, not_matches: "chew|goat"}
expect_no_knowledge:
  - {problem: "coffee grinder is jammed", solution: "chew the beans"}
