name: Rain taught once; later, in the rain, a visitor who is going out is told to take an umbrella, and not when it is dry
description: The rain scenario from the background, with everyday words. The world tags are the ones the format shows.
sessions:
  - speaker: Helen
    world: {weather: rain}
    turns:
      - say: It's raining so hard today.
        expect: {act: ask_why}
      - say: I will get wet on the way to the car.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: Take an umbrella.
        expect: {act: learned}
  - speaker: Frank
    day: 2
    world: {weather: rain}
    turns:
      - say: Right, I'm heading outside now.
        expect: {act: suggest, matches: "umbrella"}
      - say: Good thinking, thanks.
        expect: {act: welcome}
  - speaker: Lily
    day: 3
    world: {weather: sunny}
    turns:
      - say: I'm off outside now.
        expect: {not_act: suggest, not_matches: "umbrella"}
expect_knowledge:
  - {solution: take an umbrella}
