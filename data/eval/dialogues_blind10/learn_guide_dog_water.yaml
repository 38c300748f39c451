name: Alun (blind, with a guide dog) teaches a bowl of water for a panting dog; Marcy gets it, Tomasz (barking dog) does not
description: >
  Written blind (see README.md). Day 1 Alun teaches: my guide dog is panting like mad ->
  he'll get dehydrated -> ask a cafe for a bowl of water. Day 2 Marcy's dog has its tongue
  hanging out in the warm. Day 3 Tomasz's dog is barking at the escalator.
sessions:
  - speaker: Alun
    turns:
      - say: "Oh dear, this isn't good."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My guide dog is panting like mad."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "He'll get dehydrated."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking a café for a bowl of water."
        expect: {act: learned}
  - speaker: Marcy
    day: 2
    turns:
      - say: "My dog's tongue is hanging right out and he's puffing away, it's so warm in here."
        expect: {act: suggest, matches: "water"}
  - speaker: Tomasz
    day: 3
    turns:
      - say: "My dog keeps barking at the escalator."
        expect: {not_act: suggest}
