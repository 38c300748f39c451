name: A hot day makes a visitor thirsty
description: >
  Hassan complains about the heat, the robot learns that heat dehydrates and that drinking water
  helps; on another day Ines says it's boiling and gets the suggestion.
sessions:
  - speaker: Hassan
    turns:
      - say: Phew. It's SO hot today!
        expect: {act: ask_why, matches: "why being hot is a problem"}
      - say: You get dehydrated really fast.
        expect: {act: ask_solvable}
      - say: Definitely.
        expect: {act: ask_solution}
      - say: Drink plenty of water.
        expect: {act: learned}
  - speaker: Ines
    day: 4
    turns:
      - say: "it's too hot in here"
        expect:
          act: suggest
          cause: get dehydrated
          solution: drink plenty of water
          text: In order to avoid getting dehydrated, you should drink plenty of water.
expect_knowledge:
  - {problem: hot, cause: get dehydrated, solution: drink plenty of water}
