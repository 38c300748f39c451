name: A known problem gets its solution instead of "why?"
description: >
  With thirst already known (pre-taught with the `knowledge` key), a visitor who says she is
  thirsty gets the suggestion straight away; the robot does not ask why again.
knowledge:
  - {problem: thirsty, cause: get a headache, solution: drink some water, context: [food_drink], taught_by: Nora}
sessions:
  - speaker: Paula
    turns:
      - say: Hi!
        expect: {act: chat}
      - say: Well, I'm really thirsty.
        expect:
          act: suggest
          not_act: ask_why
          cause: get a headache
          solution: drink some water
          text: In order to avoid getting a headache, you should drink some water.
      - say: Good idea, thanks!
        expect: {act: welcome}
  - speaker: Quentin
    day: 2
    turns:
      - say: I was SO thirsty all morning!!
        expect: {act: suggest, not_act: ask_why, solution: drink some water}
      - say: "Ok"
        expect: {act: chat, not_act: ask_why}
