name: Craig answers "How?" with an insult; nothing is learned and Amira gets no suggestion
description: >
  Written blind (see README.md). Day 1 Craig, sarcastic, complains about the queue for the
  tills and, asked how to solve it, insults the robot. Day 2 Amira is in the same queue and
  must get no suggestion.
sessions:
  - speaker: Craig
    turns:
      - say: "Great, just great."
        expect: {act: ask_bothered}
      - say: "Obviously."
        expect: {act: ask_problem}
      - say: "The queue for the tills is a mile long."
        expect: {act: ask_why}
      - say: "I'll be late back to work."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "How should I know, you useless tin can? That's your job."
        expect: {not_act: learned}
  - speaker: Amira
    day: 2
    turns:
      - say: "This line for the checkouts is going nowhere, there must be forty people ahead of me."
        expect: {not_act: suggest}
