# The example of shared/dialogue-suite-format.md, unchanged: the format's own example must pass.
name: Max teaches the robot about freezing, Tina benefits
sessions:
  - speaker: Max
    turns:
      - say: It is so Annoying.
        expect: {act: ask_bothered, text: "Is something bothering you?"}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: It is freezing.
        expect: {act: ask_why, matches: "why freezing is a problem"}
      - say: I will get cold.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: By wearing a coat.
        expect: {act: learned}
  - speaker: Tina
    day: 2
    turns:
      - say: I am freezing.
        expect:
          act: suggest
          cause: get cold
          solution: wear a coat
          text: In order to avoid getting cold, you should wear a coat.
      - say: Thank you.
        expect: {act: welcome}
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat}
