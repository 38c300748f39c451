name: A state that is wrong is a problem (the lift is out of order)
sessions:
  - speaker: Rosa
    turns:
      - say: Excuse me, the lift is out of order.
        expect: {act: ask_why, matches: "why the lift not working is a problem"}
      - say: I can't get my pram upstairs.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Take the ramp at the end of the hall.
        expect: {act: learned}
  - speaker: Sam
    day: 2
    turns:
      - say: The lift is out of order.
        expect: {act: suggest, text: "In order to avoid not being able to get your pram upstairs, you should take the ramp at the end of the hall."}
expect_knowledge:
  - {problem: the lift is out of order, solution: take the ramp at the end of the hall}
