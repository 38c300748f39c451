name: Sharon's "solution" to her snoring husband is a joke; nothing is learned and Debbie gets no suggestion
description: Blind set 5. A joke as the answer to "How?" must not be stored or passed on.
sessions:
  - speaker: Sharon
    turns:
      - say: "My husband keeps nodding off and snoring in the cinema"
        expect: {act: ask_why}
      - say: "everyone's tutting at us, it's mortifying"
        expect: {act: ask_solvable}
      - say: "oh yes"
        expect: {act: ask_solution}
      - say: "swap him for a quieter model 😂"
        expect: {not_act: learned}
  - speaker: Debbie
    day: 2
    turns:
      - say: "my husband snores all the way through every film"
        expect: {not_act: suggest, not_matches: "swap|model"}
expect_no_knowledge:
  - {solution: swap him for a quieter model}
