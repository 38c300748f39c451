# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Bob at the hat shop answers with a joke; nothing is learned"
description: >
  Bob complains that every hat in the shop is too small, so his ears will freeze on the walk home;
  asked how to solve it, he jokes that he should shrink his head. A joke is not a solution, and next
  day Yusuf, whom no hat fits, must not get a suggestion.
sessions:
  - speaker: Bob
    day: 1
    turns:
      - say: "Oh, that's no good at all."
        expect: {act: ask_bothered}
      - say: "Yes, mate."
        expect: {act: ask_problem}
      - say: "Every hat in here is too small for me."
        expect: {act: ask_why}
      - say: "My ears will freeze on the walk home."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Shrink my head, ha ha!"
        expect: {not_act: learned}
  - speaker: Yusuf
    day: 2
    turns:
      - say: "None of these hats fit me, they're all too tight."
        expect: {not_act: suggest, not_matches: "shrink"}
expect_no_knowledge:
  - {problem: "every hat is too small", solution: "shrink my head"}
