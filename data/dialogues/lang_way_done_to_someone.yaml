name: A way done to a son, and what it avoids, are said with "her" for a daughter, and done by the one spoken to
sessions:
  - speaker: Kim
    turns:
      - say: My son is hungry.
        expect: {act: ask_why}
      - say: He gets really grumpy.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Give him a banana.
        expect: {act: learned}
  - speaker: Lou
    turns:
      - say: My daughter is starving.
        expect: {act: suggest, text: "In order to avoid her getting grumpy, you should give her a banana."}
  - speaker: Max
    turns:
      - say: My husband is hungry.
        expect: {act: suggest, text: "In order to avoid him getting grumpy, you should give him a banana."}
  - speaker: Ned
    turns:
      - say: I'm so hungry.
        expect: {act: suggest, text: "In order to avoid getting grumpy, you should give yourself a banana."}
expect_knowledge:
  - {problem: hungry, cause: get grumpy, solution: give him a banana}
