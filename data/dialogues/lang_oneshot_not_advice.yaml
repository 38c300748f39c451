name: Conditionals that are not advice teach nothing
description: >
  A request, a question, a wish, a fact, a past event, a counterfactual: none of them is a lesson,
  and none is stored or suggested, even with the sentence shape of one. Each is said to a robot
  that has just met the person.
sessions:
  - speaker: Lou
    turns:
      - say: If you see my wife, tell her I'm here.
        expect: {not_act: [learned, ask_why, ask_solvable, suggest]}
  - speaker: Meg
    turns:
      - say: When is the shop open?
        expect: {not_act: [learned, ask_why, ask_solvable, suggest]}
  - speaker: Nat
    turns:
      - say: If only it were Friday.
        expect: {not_act: [learned, ask_why, ask_solvable, suggest]}
  - speaker: Oz
    turns:
      - say: When I'm happy, I sing.
        expect: {not_act: [learned, ask_why, ask_solvable, suggest]}
  - speaker: Pia
    turns:
      - say: If you're hungry, the food court is upstairs.
        expect: {not_act: [learned, ask_why, ask_solvable, suggest]}
  - speaker: Quin
    turns:
      - say: If I had known, I would have come earlier.
        expect: {not_act: [learned, ask_why, ask_solvable, suggest]}
  - speaker: Ray
    turns:
      - say: Call me when you're ready.
        expect: {not_act: [learned, ask_why, ask_solvable, suggest]}
  - speaker: Sue
    turns:
      - say: If you want, I can help.
        expect: {not_act: [learned, ask_why, ask_solvable, suggest]}
expect_no_knowledge:
  - {}
