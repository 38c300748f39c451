name: Utterances that state no problem never get a suggestion
knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat, context: [temperature], taught_by: Max}
  - {problem: raining, cause: get wet, solution: take an umbrella, context: [weather], taught_by: Anna}
  - {problem: I need a coat, cause: get cold, solution: buy one at the coat shop, taught_by: Max}
sessions:
  - speaker: Tina
    turns:
      - say: What a lovely day.
        expect: {not_act: [suggest, ask_why, ask_bothered]}
      - say: My coat is new.
        expect: {not_act: [suggest, ask_why, ask_bothered]}
      - say: I love the rain.
        expect: {not_act: [suggest, ask_why]}
      - say: I'm warm enough, thanks.
        expect: {not_act: [suggest, ask_why]}
      - say: I bought a new scarf.
        expect: {not_act: [suggest, ask_why, ask_bothered]}
      - say: The weather is nice today.
        expect: {not_act: [suggest, ask_why]}
expect_no_knowledge:
  - {problem: my coat is new}
  - {problem: a lovely day}
