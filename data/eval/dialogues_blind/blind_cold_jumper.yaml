name: A vague complaint first, then the cold; the second visitor is "frozen"
sessions:
  - speaker: Derek
    turns:
      - say: Ugh, this is so annoying.
        expect: {act: ask_bothered}
      - say: "Yeah"
        expect: {act: ask_problem}
      - say: It's freezing in this shop.
        expect: {act: ask_why}
      - say: I'll catch a cold.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: By putting on a jumper.
        expect: {act: learned}
  - speaker: Grace
    day: 2
    turns:
      - say: I'm absolutely frozen.
        expect: {act: suggest, solution: put on a jumper, matches: "jumper"}
      - say: Thanks
        expect: {act: welcome}
expect_knowledge:
  - {cause: catch a cold, solution: put on a jumper}
