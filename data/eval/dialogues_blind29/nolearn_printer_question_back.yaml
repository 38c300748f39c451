# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Marcia answers how to fix a jamming printer with a question back; nothing is learned
description: >
  Print and copy shop. A Barbadian complains that the printer keeps jamming, so she'll be late
  handing in her forms, agrees it can be solved, then throws the question back ("How would I
  know?"). Nothing may be learned; on day 2 a New Jersey commuter with a jammed printer must
  not be told the question.
sessions:
  - speaker: Marcia
    day: 1
    turns:
      - say: "Cheese on bread, this is too much!"
        expect: {act: ask_bothered}
      - say: "Yes, man, plenty."
        expect: {act: ask_problem}
      - say: "The printer keeps jamming."
        expect: {act: ask_why}
      - say: "I gine be late handing in my forms."
        expect: {act: ask_solvable}
      - say: "Yes, I suppose."
        expect: {act: ask_solution}
      - say: "How would I know? Ain't you supposed to be the clever one?"
        expect: {not_act: learned}
  - speaker: Tony
    day: 2
    turns:
      - say: "C'mon, this printer's jammed up again, I got a train to catch."
        expect: {not_act: suggest, not_matches: "clever|how would i know"}
expect_no_knowledge:
  - {problem: "printer keeps jamming", solution: "how would I know"}
