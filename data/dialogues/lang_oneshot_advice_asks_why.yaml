name: Advice in one sentence without a consequence - the robot asks why before it stores anything
description: >
  "If you're tired, you can sit on a bench." gives a problem and its solution but not why it is a
  problem: the robot keeps the advice, asks why, and commits the whole triple with the answer.
  Whenever it is cold, Eve drinks tea: what the speaker does is advice too.
sessions:
  - speaker: Cy
    turns:
      - say: If you're tired, you can sit on a bench.
        expect: {act: ask_why, matches: "^So if you're tired, you can sit on a bench\\..*why being tired is a problem\\.$"}
      - say: I might fall asleep.
        expect: {act: learned, not_act: ask_solvable}
  - speaker: Di
    day: 2
    turns:
      - say: I'm so tired.
        expect: {act: suggest, solution: sit on a bench, text: "In order to avoid falling asleep, you should sit on a bench."}
  - speaker: Eve
    day: 2
    turns:
      - say: Whenever I'm cold I drink a hot tea.
        expect: {act: ask_why, matches: "So whenever you're cold, you can drink a hot tea\\."}
      - say: If you're cold you'll get ill.
        expect: {act: learned, text: "So if you're cold, you'll get ill, and you should drink a hot tea. Thank you, I will remember that."}
  - speaker: Flo
    day: 3
    turns:
      - say: I'm cold.
        expect: {act: suggest, text: "In order to avoid getting ill, you should drink a hot tea."}
expect_knowledge:
  - {problem: tired, cause: fall asleep, solution: sit on a bench}
  - {problem: cold, cause: get ill, solution: drink a hot tea}
