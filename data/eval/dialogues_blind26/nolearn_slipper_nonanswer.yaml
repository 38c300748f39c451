# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Rosa's slipper with a hole: a non-answer is no solution, so nothing is learned and Albert gets nothing"
description: >
  Sock and slipper stall. A Peruvian says her slippers have a hole in the toe and her toes get
  cold; asked how to solve it, she only says she doesn't know. Nothing may be learned; on day 2
  a grandfather who keeps losing his thread, with a rip at the front of his slipper, must get no
  suggestion.
sessions:
  - speaker: Rosa
    day: 1
    turns:
      - say: "Ay, so annoying, really."
        expect: {act: ask_bothered}
      - say: "Yes, a little."
        expect: {act: ask_problem}
      - say: "My slippers have a hole in the toe."
        expect: {act: ask_why}
      - say: "My toes get cold."
        expect: {act: ask_solvable}
      - say: "Yes, I think."
        expect: {act: ask_solution}
      - say: "Mmm... I don't know... maybe... I don't know."
        expect: {not_act: learned}
  - speaker: Albert
    day: 2
    turns:
      - say: "There's a great rip at the front of my slipper and my toe's poking through, now what was I... yes, the slipper."
        expect: {not_act: suggest, not_matches: 'mmm|know\.\.\.'}
expect_no_knowledge:
  - {problem: "slippers have a hole in the toe", solution: "I don't know"}
