name: Broken lift with a pram; the second visitor says "elevator"
sessions:
  - speaker: Aisha
    turns:
      - say: The lift is out of order again.
        expect: {act: ask_why}
      - say: I cant get the pram up to the second floor
        expect: {act: ask_solvable}
      - say: "Yep"
        expect: {act: ask_solution}
      - say: By using the other lift at the car park entrance.
        expect: {act: learned}
  - speaker: Kevin
    day: 4
    turns:
      - say: The elevator isn't working.
        expect: {act: suggest, solution: use the other lift at the car park entrance, matches: "car park"}
      - say: Cheers, appreciate it.
        expect: {act: welcome}
expect_knowledge:
  - {cause: get the pram up to the second floor, solution: use the other lift at the car park entrance}
