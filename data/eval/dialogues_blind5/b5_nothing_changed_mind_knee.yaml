name: Pat says his sore knee can be solved, then changes his mind; nothing is learned and Ron gets no suggestion
description: Blind set 5. A teacher who takes back "yes" before giving any solution.
sessions:
  - speaker: Pat
    turns:
      - say: "My knee's giving me gyp on these stairs"
        expect: {act: ask_why}
      - say: "I can hardly get up to the cinema"
        expect: {act: ask_solvable}
      - say: "yeah I suppose"
        expect: {act: ask_solution}
      - say: "actually no, scrap that, nothing helps, it's just old age"
        expect: {not_act: learned}
  - speaker: Ron
    day: 3
    turns:
      - say: "my knee really hurts on the stairs"
        expect: {not_act: suggest}
expect_no_knowledge:
  - {solution: old age}
  - {solution: scrap that}
