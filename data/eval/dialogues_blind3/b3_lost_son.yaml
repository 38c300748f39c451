name: Helen cannot find her son; Raj's son is missing
sessions:
  - speaker: Helen
    turns:
      - say: I can't find my son!
        expect: {act: ask_why}
      - say: He's only four, he could get hurt.
        expect: {act: ask_solvable}
      - say: "Yes!"
        expect: {act: ask_solution}
      - say: Tell security, they can make an announcement.
        expect: {act: learned}
  - speaker: Raj
    day: 2
    turns:
      - say: Oh no, my son is missing.
        expect: {act: suggest, matches: "security"}
