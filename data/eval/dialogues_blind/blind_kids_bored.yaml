name: Bored children; the teacher answers "is it solvable" with the solution straight away
sessions:
  - speaker: Steve
    turns:
      - say: My kids are bored out of their minds.
        expect: {act: ask_why}
      - say: They'll start fighting with each other.
        expect: {act: ask_solvable}
      - say: Yes, take them to the soft play area.
        expect: {act: learned, not_act: ask_solution}
  - speaker: Amira
    day: 2
    turns:
      - say: The children are so bored.
        expect: {act: suggest, matches: "soft play|play area"}
      - say: Great idea, thanks.
        expect: {act: welcome}
