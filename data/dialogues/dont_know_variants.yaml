name: Many ways of saying "I don't know"
description: >
  "Dunno", "no clue", "beats me", "I'm not sure": every one is an answer, never a cause or a
  solution, wherever it comes in the learning dialogue.
sessions:
  - speaker: Egon
    turns:
      - say: I'm so tired.
        expect: {act: ask_why}
      - say: dunno
        expect: {act: sympathize}
      - say: I'm tired!!
        expect: {act: ask_why}
      - say: Because I will fall asleep at work.
        expect: {act: ask_solvable}
      - say: Beats me.
        expect: {act: sympathize, text: "Never mind. Maybe someone else knows, and then I can tell you."}
  - speaker: Fay
    turns:
      - say: Argh, this is awful.
        expect: {act: ask_bothered}
      - say: I'm not sure.
        expect: {act: ask_problem}
      - say: I am so tired.
        expect: {act: ask_solvable, matches: "fall asleep"}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: No clue, sorry.
        expect: {act: sympathize}
expect_knowledge:
  - {problem: tired, cause: fall asleep}
expect_no_knowledge:
  - {cause: dunno}
  - {solution: beats me}
  - {solution: no clue}
  - {problem: tired, solution: sorry}
