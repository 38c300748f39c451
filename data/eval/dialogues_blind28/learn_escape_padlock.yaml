# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Escape room: a Welsh valleys grandmother teaches about a jammed padlock; a Ugandan player benefits"
description: >
  Setting: escape room. Day 1 Gwen (Welsh valleys grandmother) teaches: the padlock on the clue box is jammed ->
  they will run out of time and lose the game -> press the help button for the game master. Day 2 Brenda
  (Ugandan) says the lock on the puzzle chest is stuck and refuses to open. Day 3 Dave (Black Country) says
  they got the padlock open in the end: the same trouble, already over.
sessions:
  - speaker: "Gwen"
    day: 1
    turns:
      - say: "Duw, Duw, there's a palaver, mun."
        expect: {act: "ask_bothered"}
      - say: "Oh aye, love, there is."
        expect: {act: "ask_problem"}
      - say: "The padlock on the clue box is jammed."
        expect: {act: "ask_why"}
      - say: "We'll run out of time and lose the game."
        expect: {act: "ask_solvable"}
      - say: "Oh, I should think so, yes."
        expect: {act: "ask_solution"}
      - say: "Press the help button and the game master comes to sort it."
        expect: {act: "learned"}
  - speaker: "Brenda"
    day: 2
    turns:
      - say: "Eh, the lock on this puzzle chest is stuck, it is refusing to open."
        expect: {act: "suggest", matches: "help button"}
      - say: "Thank you so much, you are so kind."
        expect: {act: "welcome"}
  - speaker: "Dave"
    day: 3
    turns:
      - say: "We got the padlock on the clue box open in the end, it was just stiff, ar."
        expect: {not_act: "suggest", not_matches: "help button"}
expect_knowledge:
  - {problem: "padlock on the clue box jammed", cause: "run out of time", solution: "press the help button"}
