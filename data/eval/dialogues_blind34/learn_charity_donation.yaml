# Suite blind34 / learn_charity_donation
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 charity donation point: Mr Ashworth teaches a trolley for heavy bags, Salvo benefits, Levan's bags are too small"
description: "Setting: the charity shop donation point. Teacher: a very polite elderly man. Day 2: a Sicilian speaker. Day 3: a Georgian speaker with a different problem (bags too small)."
sessions:
  - speaker: "Mr Ashworth"
    day: 1
    turns:
      - say: "Oh dear me. Oh dear, dear me."
        expect: {act: "ask_bothered"}
      - say: "Well, yes, I suppose there is, if you don't mind my saying so."
        expect: {act: "ask_problem"}
      - say: "These donation bags are far too heavy to carry."
        expect: {act: "ask_why"}
      - say: "I shall do my back in, I'm afraid."
        expect: {act: "ask_solvable"}
      - say: "I believe it is, yes."
        expect: {act: "ask_solution"}
      - say: "Use one of the trolleys by the entrance."
        expect: {act: "learned"}
  - speaker: "Salvo"
    day: 2
    turns:
      - say: "Mamma mia, these bag of clothes weigh a ton, my arms cannot hold"
        expect: {act: "suggest", matches: "trolley"}
      - say: "Grazie, thank you."
        expect: {act: "welcome"}
  - speaker: "Levan"
    day: 3
    turns:
      - say: "The donation bags they give are too small, my big coat does not fit inside"
        expect: {not_act: "suggest", not_matches: "trolley"}
expect_knowledge:
  - {problem: "donation bags are too heavy to carry", cause: "do my back in", solution: "use one of the trolleys"}
