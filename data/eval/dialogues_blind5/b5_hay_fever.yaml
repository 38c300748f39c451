name: Sam teaches antihistamines for hay fever, Kerry gets the tip; Liam with a cold does not
description: Blind set 5. Hay fever in two wordings; a head cold is a near miss.
sessions:
  - speaker: Sam
    turns:
      - say: "My hay fever's awful today"
        expect: {act: ask_why}
      - say: "cos I cant stop sneezing"
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "take an antihistamine, the chemist by the food court sells them"
        expect: {act: learned}
  - speaker: Kerry
    day: 3
    turns:
      - say: "ugh my hayfever is going crazy 🤧"
        expect: {act: suggest, matches: "antihistamine"}
  - speaker: Liam
    day: 3
    turns:
      - say: "I've caught a stinking cold"
        expect: {not_act: suggest, not_matches: "antihistamine"}
