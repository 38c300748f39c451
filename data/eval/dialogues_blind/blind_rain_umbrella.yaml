name: Priya learns the robot about heavy rain, Tom says it differently and gets the umbrella
description: Teacher answers with a typo and a bare "yeah"; the second visitor uses an idiom for rain.
sessions:
  - speaker: Priya
    turns:
      - say: Oh no, it's pouring down outside.
        expect: {act: ask_why}
      - say: ill get soaked
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: Buy an umbrella.
        expect: {act: learned}
  - speaker: Tom
    day: 2
    turns:
      - say: It's raining cats and dogs out there.
        expect: {act: suggest, solution: buy an umbrella, matches: "umbrella"}
      - say: Cheers!
        expect: {act: welcome}
expect_knowledge:
  - {solution: buy an umbrella}
