name: Small talk about the mall teaches nothing
sessions:
  - speaker: Ola
    turns:
      - say: I like this mall.
        expect: {not_act: [ask_why, suggest, learned]}
      - say: I'm meeting my sister for lunch.
        expect: {not_act: [ask_why, suggest, learned]}
      - say: My son is five.
        expect: {not_act: [ask_why, suggest, learned]}
      - say: I found my keys.
        expect: {not_act: [ask_why, suggest, learned]}
      - say: The lift is working again.
        expect: {not_act: [ask_why, suggest, learned]}
expect_no_knowledge:
  - {}
