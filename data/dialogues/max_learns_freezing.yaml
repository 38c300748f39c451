name: Max teaches the robot about freezing, line for line
description: >
  The learning example of the background, verbatim: every one of the robot's six lines must be
  exactly the text of the example, and the triple freezing -> get cold -> wear a coat is stored.
sessions:
  - speaker: Max
    turns:
      - say: It is so Annoying.
        expect: {act: ask_bothered, text: "Is something bothering you?"}
      - say: "Yes."
        expect: {act: ask_problem, text: "So what is the problem?"}
      - say: It is freezing.
        expect:
          act: ask_why
          text: "I have no solution for this. I am sorry. I would like to understand, why freezing is a problem."
      - say: I will get cold.
        expect: {act: ask_solvable, text: "Is it possible to solve this?"}
      - say: "Yes."
        expect: {act: ask_solution, text: "How?"}
      - say: By wearing a coat.
        expect: {act: learned, text: "OK, good to know."}
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat}
