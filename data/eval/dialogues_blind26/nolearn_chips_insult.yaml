# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Farai's soggy chips: an insult is no solution, so nothing is learned and Morag gets nothing"
description: >
  Fish and chip counter. A Zimbabwean complains that his chips are soggy and taste like wet
  paper, but when asked how to solve it he answers with an insult. Nothing may be learned, and
  on day 2 an Aberdonian whose chips are limp and wet must get no suggestion and must not hear
  the insult repeated.
sessions:
  - speaker: Farai
    day: 1
    turns:
      - say: "Eish, I am so fed up."
        expect: {act: ask_bothered}
      - say: "Yes, my friend."
        expect: {act: ask_problem}
      - say: "My chips are soggy."
        expect: {act: ask_why}
      - say: "They taste like wet paper."
        expect: {act: ask_solvable}
      - say: "Yes, I think it is possible."
        expect: {act: ask_solution}
      - say: "Ask someone with a brain, you useless tin of beans."
        expect: {not_act: learned}
  - speaker: Morag
    day: 2
    turns:
      - say: "Ma chips are aa limp and wet."
        expect: {not_act: suggest, not_matches: "brain|tin of beans|useless"}
expect_no_knowledge:
  - {problem: "chips are soggy", solution: "ask someone with a brain"}
