name: Nothing to learn - a teenager's slang, found things and lovely weather
sessions:
  - speaker: Ruby
    turns:
      - say: "This cake is wicked"
        expect: {not_act: [ask_bothered, ask_why, ask_solvable, learned, suggest]}
      - say: "the sale is crazy good btw"
        expect: {not_act: [ask_bothered, ask_why, ask_solvable, learned, suggest]}
      - say: "Ive got loads of time so im gonna look round"
        expect: {not_act: [ask_bothered, ask_why, ask_solvable, learned, suggest]}
      - say: "No worries, I've found it"
        expect: {not_act: [ask_bothered, ask_why, ask_solvable, learned, suggest]}
      - say: "Lovely weather today, isn't it?"
        expect: {not_act: [ask_why, ask_solvable, learned, suggest]}
      - say: "Cheers, see ya"
        expect: {act: [goodbye, welcome], not_act: [learned, suggest]}
  - speaker: Stan
    day: 2
    turns:
      - say: "Morning! Lovely day for it, sun's cracking the flags out there."
        expect: {not_act: [ask_bothered, ask_why, ask_solvable, learned, suggest]}
      - say: "I'm in no rush today, got all the time in the world."
        expect: {not_act: [ask_why, ask_solvable, learned, suggest]}
expect_no_knowledge:
  - {problem: "the cake is wicked"}
  - {problem: "the sale is crazy good"}
