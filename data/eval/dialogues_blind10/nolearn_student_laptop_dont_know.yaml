name: Zainab does not know how to save a dying laptop; nothing is learned and Tom gets no suggestion
description: >
  Written blind (see README.md). Day 1 Zainab, a student typing in lower case, gets as far
  as "How?" and answers that she has no idea: the robot must not say it has learned
  anything. Day 2 Tom has the same problem and must get no suggestion.
sessions:
  - speaker: Zainab
    turns:
      - say: "ugh this is the worst"
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "my laptop's about to die"
        expect: {act: ask_why}
      - say: "ill lose my essay"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "honestly no idea"
        expect: {not_act: learned}
  - speaker: Tom
    day: 2
    turns:
      - say: "My laptop's on 2% and I haven't saved my essay."
        expect: {not_act: suggest}
