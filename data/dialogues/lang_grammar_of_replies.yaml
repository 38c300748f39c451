name: Replies are grammatical for states, subjects and negations
sessions:
  - speaker: Zed
    turns:
      - say: My phone is dead.
        expect: {act: ask_why, matches: "why your phone being dead is a problem", not_matches: "being freezing"}
      - say: I can't call my wife.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Charge it at the kiosk.
        expect: {act: learned}
  - speaker: Abe
    day: 2
    turns:
      - say: My phone is dead.
        expect: {act: suggest, text: "In order to avoid not being able to call your wife, you should charge it at the kiosk."}
