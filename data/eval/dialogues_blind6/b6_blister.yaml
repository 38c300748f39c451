name: Sean's new boots gave him a blister, Ruth gets the plaster tip; Dev's snapped heel does not
description: Blind set 6. A small injury from shoes; the near miss is a broken shoe.
sessions:
  - speaker: Sean
    turns:
      - say: "These new boots have given me a massive blister on my heel"
        expect: {act: ask_why}
      - say: "every step's agony"
        expect: {act: ask_solvable}
      - say: "I think so yeah"
        expect: {act: ask_solution}
      - say: "stick a blister plaster on it, the chemist downstairs sells them"
        expect: {act: learned}
  - speaker: Ruth
    day: 2
    turns:
      - say: "my shoes have rubbed and I've got a blister on my foot"
        expect: {act: suggest, matches: "plaster"}
      - say: "oh brilliant, thank you"
        expect: {act: welcome}
  - speaker: Dev
    day: 2
    turns:
      - say: "the heel's just snapped off my shoe"
        expect: {not_act: suggest, not_matches: "plaster"}
