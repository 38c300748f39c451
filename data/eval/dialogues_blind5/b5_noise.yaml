name: Gloria finds it too loud, Kevin who finds it too noisy gets the quiet room; Nadia in the crowd does not
description: Blind set 5. Noise; the near miss is crowding.
sessions:
  - speaker: Gloria
    turns:
      - say: "it's so loud in here I can't hear myself think"
        expect: {act: ask_why}
      - say: "gives me a banging headache"
        expect: {act: ask_solvable}
      - say: "yeah defo"
        expect: {act: ask_solution}
      - say: "go and sit in the quiet room on level 2"
        expect: {act: learned}
  - speaker: Kevin
    day: 2
    turns:
      - say: "It's way too noisy in this place"
        expect: {act: suggest, matches: "quiet room"}
  - speaker: Nadia
    day: 2
    turns:
      - say: "it's rammed, you can't move for people"
        expect: {not_act: suggest, not_matches: "quiet room"}
