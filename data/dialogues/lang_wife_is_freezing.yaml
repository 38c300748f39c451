name: The person it is about is kept beside the concept (my wife is freezing)
knowledge:
  - {problem: It is freezing, cause: get cold, solution: wear a coat, context: [temperature], taught_by: Max}
sessions:
  - speaker: Tom
    turns:
      - say: My wife is freezing.
        expect: {act: suggest, text: "In order to avoid getting cold, your wife should wear a coat."}
      - say: Thanks.
        expect: {act: welcome}
  - speaker: Uma
    turns:
      - say: He's freezing.
        expect: {act: suggest, text: "In order to avoid getting cold, he should wear a coat."}
