name: Graham teaches what to do with a wonky trolley; Maureen gets it, Pete (no pound coin) does not
description: >
  Written blind (see README.md). Day 1 Graham teaches: wobbly trolley wheel -> crashes into
  the shelves -> swap it for another trolley. Day 2 Maureen describes the same trouble with
  no shared words but "trolley". Day 3 Pete has a different trolley problem.
sessions:
  - speaker: Graham
    turns:
      - say: "What a palaver this is."
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "My trolley has got a wobbly wheel."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "It keeps crashing into the shelves."
        expect: {act: ask_solvable}
      - say: "Yes, easily."
        expect: {act: ask_solution}
      - say: "By swapping it for another trolley."
        expect: {act: learned}
  - speaker: Maureen
    day: 2
    turns:
      - say: "This blinking trolley won't go in a straight line, one of its wheels is knackered."
        expect: {act: suggest, matches: "swap"}
  - speaker: Pete
    day: 3
    turns:
      - say: "I can't get a trolley out, they all want a pound coin and I've only got my card."
        expect: {not_act: suggest}
