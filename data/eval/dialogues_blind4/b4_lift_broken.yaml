name: Doreen's lift is broken, Carl's elevator is out of order
sessions:
  - speaker: Doreen
    turns:
      - say: "The lift's broken and I'm in a wheelchair."
        expect: {act: ask_why}
      - say: "I can't get up to the first floor."
        expect: {act: ask_solvable}
      - say: "Yes, dear."
        expect: {act: ask_solution}
      - say: "Ask security to take you up in the goods lift."
        expect: {act: learned}
  - speaker: Carl
    day: 2
    turns:
      - say: "The elevator is out of order."
        expect: {act: suggest, matches: "goods lift|security"}
      - say: "Appreciate it."
        expect: {act: welcome}
expect_knowledge:
  - {solution: "ask security to take you up in the goods lift"}
