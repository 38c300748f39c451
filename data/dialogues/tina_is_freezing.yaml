name: Tina is freezing and gets Max's advice
description: >
  The using example of the background, verbatim, on knowledge Max taught earlier (given with the
  `knowledge` key): "I am freezing." matches Max's "It is freezing", the reply inflects the cause
  and the solution, and thanks confirm the triple.
knowledge:
  - {problem: It is freezing, cause: I will get cold, solution: By wearing a coat, context: [temperature], taught_by: Max}
sessions:
  - speaker: Tina
    day: 2
    turns:
      - say: I am freezing.
        expect:
          act: suggest
          problem: freezing
          cause: get cold
          solution: wear a coat
          text: In order to avoid getting cold, you should wear a coat.
      - say: Thank you.
        expect: {act: welcome, text: "You're welcome."}
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat}
