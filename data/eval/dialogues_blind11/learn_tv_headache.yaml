name: "blind11: Mr Patel teaches about \"The noise from the demo TVs is giving me a headache.\"; Nomvula benefits, Barry (near miss) does not"
description: "Written blind on 2026-12-24. Setting: electronics store with a wall of demo TVs. Teacher: Mr Patel, part of an older couple. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Mr Patel"
    day: 1
    turns:
      - say: "Honestly, this is unbearable."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The noise from the demo TVs is giving me a headache."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't think straight."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "By going to the quiet room at the back of the store."
        expect: {act: learned}
  - speaker: "Nomvula"
    day: 2
    turns:
      - say: "All those tellies blaring at once have made my head pound."
        expect: {act: suggest, matches: "quiet room"}
  - speaker: "Barry"
    day: 3
    turns:
      - say: "The telly I bought here yesterday has got no sound."
        expect: {not_act: suggest}
