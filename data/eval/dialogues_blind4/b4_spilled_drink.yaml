name: Liam spills coke on his jeans, Ella spills her drink on her trousers
sessions:
  - speaker: Liam
    turns:
      - say: "Oops, I've spilt my coke all down my jeans"
        expect: {act: ask_why}
      - say: "theyre all sticky and ive got a date later"
        expect: {act: ask_solvable}
      - say: "yeh"
        expect: {act: ask_solution}
      - say: "Use the hand dryer in the toilets."
        expect: {act: learned}
  - speaker: Ella
    day: 2
    turns:
      - say: "Oh no, I've spilled my drink all over my trousers."
        expect: {act: suggest, matches: "hand dryer"}
expect_knowledge:
  - {solution: "use the hand dryer in the toilets"}
