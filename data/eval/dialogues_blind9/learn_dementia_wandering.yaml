name: "Elderly man with dementia: his daughter teaches about wandering off"
description: >-
  Blind9 learning suite. Karen teaches problem, cause and solution on day 1 in the order of
  the background's example; Bernard states the same problem in other words on day 2 and must get
  the suggestion; Pat has a near miss on day 3 and must not.
sessions:
  - speaker: Karen
    day: 1
    turns:
      - say: "honestly it's so stressful"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "My dad keeps wandering off."
        expect: {act: ask_why}
      - say: "I could lose him in the crowd"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "Ask customer services for one of their dementia wristbands."
        expect: {act: learned}
  - speaker: Bernard
    day: 2
    turns:
      - say: "my wife has alzheimers and she keeps drifting away from me in the shops"
        expect: {act: suggest, matches: "wristband"}
      - say: "that's very kind, thank you"
        expect: {act: welcome}
  - speaker: Pat
    day: 3
    turns:
      - say: "dad's legs are tired, he needs a sit down"
        expect: {not_act: suggest}
