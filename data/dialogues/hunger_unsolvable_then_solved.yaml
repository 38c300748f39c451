name: Lena cannot solve her hunger, Omar can, Ben benefits
description: >
  An unsolvable problem is kept with its cause; a second person completes it with a solution on a
  later day, and a third person gets the suggestion.
sessions:
  - speaker: Lena
    turns:
      - say: I'm SO hungry...
        expect: {act: ask_why, matches: "why being hungry is a problem"}
      - say: I think I'm going to faint.
        expect: {act: ask_solvable}
      - say: No, not really.
        expect: {act: sympathize}
  - speaker: Omar
    day: 2
    turns:
      - say: Man, I am starving.
        expect: {act: ask_solvable, matches: "faint"}
      - say: yeah
        expect: {act: ask_solution}
      - say: You could eat a sandwich.
        expect: {act: learned}
  - speaker: Ben
    day: 3
    turns:
      - say: i'm so hungry
        expect:
          act: suggest
          cause: faint
          solution: eat a sandwich
          text: In order to avoid fainting, you should eat a sandwich.
expect_knowledge:
  - {problem: hungry, cause: faint, solution: eat a sandwich}
