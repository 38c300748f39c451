name: "Passport photo booth: Dev teaches cashback for a coins-only booth, Marta benefits, Ben's swallowed money gets nothing"
description: >
  Written blind (see README.md). Day 2 is a Spanish tourist with little
  English; day 3 is a different booth problem.
sessions:
  - speaker: Dev
    day: 1
    turns:
      - say: "I'm so fed up with today."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The photo booth only takes coins."
        expect: {act: ask_why}
      - say: "I can't get my passport photos done today."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By getting cashback at the newsagent next door."
        expect: {act: learned}
  - speaker: Marta
    day: 2
    turns:
      - say: "Excuse me, this photo machine, it want only coins, and I have only my card."
        expect: {act: suggest, matches: "cashback"}
      - say: "Ah, thank you, thank you."
        expect: {act: welcome}
  - speaker: Ben
    day: 3
    turns:
      - say: "The photo booth took my money and didn't give me any photos."
        expect: {not_act: suggest}
