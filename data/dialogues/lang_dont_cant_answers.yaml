name: '"dont know" and "cant" without apostrophes are read as meant'
sessions:
  - speaker: Oz
    turns:
      - say: i cant find my car
        expect: {act: ask_why, matches: "not being able to find your car"}
      - say: i dont know
        expect: {act: sympathize}
expect_no_knowledge:
  - {}
