name: A problem and its consequence in one sentence are both learned, not asked again
sessions:
  - speaker: Ed
    turns:
      - say: It's pouring and I'll get soaked.
        expect: {act: ask_solvable, text: "So pouring can make you get soaked. Is it possible to solve this?"}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Take an umbrella.
        expect: {act: learned}
  - speaker: Flo
    day: 2
    turns:
      - say: It's raining.
        expect: {act: suggest, text: "In order to avoid getting soaked, you should take an umbrella."}
  - speaker: Gus
    day: 2
    turns:
      - say: It's freezing and I won't be able to feel my fingers.
        expect: {act: ask_solvable, matches: "^So freezing can make you not be able to feel your fingers", not_matches: "being freezing"}
      - say: "No."
        expect: {act: sympathize}
expect_knowledge:
  - {problem: pouring, cause: get soaked, solution: take an umbrella}
  - {problem: freezing, cause: "I won't be able to feel my fingers"}
