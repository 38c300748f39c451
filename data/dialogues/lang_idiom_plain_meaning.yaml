name: Idioms meet what was learned from the plain words, and good news is no problem
sessions:
  - speaker: Max
    turns:
      - say: I am hungry.
        expect: {act: ask_why}
      - say: I will faint.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Eat a sandwich.
        expect: {act: learned}
      - say: I'm tired.
        expect: {act: ask_why}
      - say: I will fall asleep.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Sit down on a bench.
        expect: {act: learned}
  - speaker: Tina
    day: 2
    turns:
      - say: I could eat a horse!
        expect: {act: suggest, text: "In order to avoid fainting, you should eat a sandwich."}
      - say: Thanks.
        expect: {act: welcome}
      - say: And I'm dead on my feet.
        expect: {act: suggest, solution: sit down on a bench}
  - speaker: Uma
    day: 2
    turns:
      - say: I'm over the moon!
        expect: {not_act: [suggest, ask_why, ask_bothered]}
      - say: I'm right as rain now.
        expect: {not_act: [suggest, ask_why, ask_bothered]}
      - say: It was a piece of cake.
        expect: {not_act: [suggest, ask_why, ask_bothered]}
expect_no_knowledge:
  - {problem: eat a horse}
  - {problem: moon}
