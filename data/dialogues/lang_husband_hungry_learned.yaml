name: Learned about a companion, suggested to the speaker (my husband is hungry)
sessions:
  - speaker: Vera
    turns:
      - say: My husband is hungry.
        expect: {act: ask_why, matches: "your husband being hungry"}
      - say: He gets grumpy.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Get him a sandwich at the bakery.
        expect: {act: learned}
  - speaker: Walt
    day: 2
    turns:
      - say: I'm so hungry.
        expect: {act: suggest}
expect_knowledge:
  - {problem: hungry}
