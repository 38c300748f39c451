name: A liked thing and an enough state are not problems, a real one is
sessions:
  - speaker: Hana
    turns:
      - say: I love the snow.
        expect: {not_act: [ask_why, suggest]}
      - say: It's hot enough in here.
        expect: {not_act: [ask_why, suggest]}
      - say: Ugh, it's boiling in here.
        expect: {act: ask_why}
expect_no_knowledge:
  - {}
