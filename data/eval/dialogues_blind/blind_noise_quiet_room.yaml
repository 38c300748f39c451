name: Too noisy to take a phone call
sessions:
  - speaker: Femi
    turns:
      - say: It's so noisy in here.
        expect: {act: ask_why}
      - say: I can't hear my mum on the phone.
        expect: {act: ask_solvable}
      - say: "Sure"
        expect: {act: ask_solution}
      - say: Go to the quiet room on level two.
        expect: {act: learned}
  - speaker: Hannah
    day: 2
    turns:
      - say: It's way too loud here.
        expect: {act: suggest, solution: go to the quiet room on level two, matches: "quiet room"}
      - say: Ta
        expect: {act: welcome}
