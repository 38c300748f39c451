name: Emoji are not part of concepts
knowledge:
  - {problem: It is freezing, cause: get cold, solution: wear a coat, taught_by: Max}
sessions:
  - speaker: Pat
    turns:
      - say: "I'm freezing 🥶🥶"
        expect: {act: suggest, text: "In order to avoid getting cold, you should wear a coat."}
  - speaker: Quin
    turns:
      - say: "It's raining 🌧️"
        expect: {act: ask_why, matches: "why raining is a problem", not_matches: "🌧"}
      - say: "I'll get wet 😩"
        expect: {act: ask_solvable}
      - say: "Yes 👍"
        expect: {act: ask_solution}
      - say: "Take an umbrella ☂️"
        expect: {act: learned}
expect_knowledge:
  - {problem: raining, cause: get wet, solution: take an umbrella}
