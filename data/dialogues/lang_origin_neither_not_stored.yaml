name: A why-answer that is another problem with its own origin is neither, and is not stored
description: >
  "My feet hurt after all this walking" says why the feet hurt, not why freezing is a problem:
  it is not stored as freezing -> feet hurt (nor freezing <- walking); the robot asks again.
sessions:
  - speaker: Lea
    turns:
      - say: It is freezing.
        expect: {act: ask_why}
      - say: My feet hurt after all this walking.
        expect: {act: [clarify, ask_why], not_act: [ask_solvable, learned]}
      - say: "I don't know."
        expect: {act: sympathize}
  - speaker: Tom
    day: 2
    turns:
      - say: It is freezing.
        expect: {act: ask_why, not_act: suggest}
      - say: What do you mean?
        expect: {act: [clarify, ask_why], not_act: learned}
      - say: "No."
        expect: {not_act: [learned, ask_solvable]}
expect_no_knowledge:
  - {}
