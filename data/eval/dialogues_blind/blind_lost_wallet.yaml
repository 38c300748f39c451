name: A lost wallet, taught with a missing apostrophe; found again by "can't find"
sessions:
  - speaker: Tariq
    turns:
      - say: Ive lost my wallet
        expect: {act: ask_why}
      - say: I cant pay for my shopping.
        expect: {act: ask_solvable}
      - say: "Yes, I think so"
        expect: {act: ask_solution}
      - say: Go to the lost property office on the ground floor.
        expect: {act: learned}
  - speaker: Megan
    day: 2
    turns:
      - say: I can't find my wallet anywhere.
        expect: {act: suggest, matches: "lost property"}
      - say: Thanks, I'll try that
        expect: {act: welcome}
