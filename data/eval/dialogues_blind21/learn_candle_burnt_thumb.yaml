# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Maureen teaches about burnt my thumb on the wax at the candle-making workshop, Ruby benefits"
description: "Setting: candle-making workshop. Teacher Maureen (Lancashire) on day 1; Ruby (child of eight) states the same problem in other words on day 2; Steph (Essex) on day 3 is a near miss: wax trouble, but on clothes, not a burn."
sessions:
  - speaker: "Maureen"
    turns:
      - say: "Ooh, flippin' heck."
        expect: {act: ask_bothered}
      - say: "Yeah, there is, love."
        expect: {act: ask_problem}
      - say: "I've burnt me thumb on the wax."
        expect: {act: ask_why}
      - say: "It's stinging like mad."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Hold it under the cold tap for ten minutes."
        expect: {act: learned}
  - speaker: "Ruby"
    day: 2
    turns:
      - say: "I touched the hot wax and my thumb got burned."
        expect: {act: suggest, matches: "cold tap"}
      - say: "Thanks robot!"
        expect: {act: welcome}
  - speaker: "Steph"
    day: 3
    turns:
      - say: "I've got wax all down me jumper and it won't come off."
        expect: {not_act: suggest, not_matches: "cold tap"}
expect_knowledge:
  - {problem: "burnt my thumb on the wax", cause: "stinging", solution: "hold it under the cold tap"}
