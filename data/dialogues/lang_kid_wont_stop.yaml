name: Someone with the speaker who won't stop is a problem
sessions:
  - speaker: Eva
    turns:
      - say: My kid won't stop screaming.
        expect: {act: ask_why, matches: "your kid"}
      - say: Everyone is staring at us.
        expect: {act: ask_solvable}
      - say: "No."
        expect: {act: sympathize}
expect_knowledge:
  - {cause: everyone is staring at us}
