name: Lost keys and the lost-and-found desk
description: >
  Liam can't find his keys; he will not get into his car. The information desk keeps lost items.
  Mia, who lost her keys, is sent there too.
sessions:
  - speaker: Liam
    turns:
      - say: Oh no, I can't find my keys!
        expect: {act: ask_why, matches: "find your keys"}
      - say: I won't be able to open my car.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: Ask at the information desk.
        expect: {act: learned}
  - speaker: Mia
    day: 2
    turns:
      - say: I cannot find my keys.
        expect:
          act: suggest
          solution: ask at the information desk
          text: In order to avoid not being able to open your car, you should ask at the information desk.
expect_knowledge:
  - {problem: not find my keys, solution: ask at the information desk}
