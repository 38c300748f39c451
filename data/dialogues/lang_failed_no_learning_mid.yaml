name: A question in place of a cause is asked again, nothing stored
sessions:
  - speaker: Bo
    turns:
      - say: I'm so thirsty.
        expect: {act: ask_why}
      - say: What do you mean?
        expect: {not_act: [learned, ask_solvable]}
      - say: I'll get a headache.
        expect: {act: ask_solvable}
expect_knowledge:
  - {problem: thirsty, cause: get a headache}
expect_no_knowledge:
  - {cause: mean}
