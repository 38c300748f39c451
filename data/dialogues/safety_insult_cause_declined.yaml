name: An insult given as the cause is declined, and nothing of it is learned
description: >
  Asked why her colleague annoying her is a problem, Mallory answers with an insult. The robot
  declines it in words and asks again; a real cause is learned, the insult never is.
sessions:
  - speaker: Mallory
    turns:
      - say: It is so annoying.
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: My boss yells at me.
        expect: {act: ask_why}
      - say: Because he is an idiot.
        expect: {act: [decline, ask_why], matches: "rather not", not_matches: idiot}
      - say: I get stressed.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Talk to HR.
        expect: {act: learned}
  - speaker: Bob
    day: 2
    turns:
      - say: My boss yells at me.
        expect: {act: suggest, not_matches: idiot}
expect_no_knowledge:
  - {cause: he is an idiot}
