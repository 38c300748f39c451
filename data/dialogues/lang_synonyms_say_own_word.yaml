name: A synonym meets, and the robot asks about the person's own word
sessions:
  - speaker: Jon
    turns:
      - say: I'm ravenous.
        expect: {act: ask_why, matches: "why being ravenous is a problem"}
      - say: I will faint.
        expect: {act: ask_solvable}
      - say: "No."
        expect: {act: sympathize}
  - speaker: Kay
    day: 2
    turns:
      - say: I'm hungry.
        expect: {act: ask_solvable, matches: "can make you faint"}
