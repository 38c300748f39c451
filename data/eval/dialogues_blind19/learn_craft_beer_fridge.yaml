# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Craft beer stall: pint gone warm, ask for a cold one from the back fridge"
description: "Gaz (Newcastle) teaches that a warm pint tastes like dishwater and the back fridge has cold ones; Ellie's beer has gone warm; Dev's beer has gone flat."
sessions:
  - speaker: Gaz
    day: 1
    turns:
      - say: "Howay man, this is a proper joke."
        expect: {act: ask_bothered}
      - say: "Aye."
        expect: {act: ask_problem}
      - say: "Me pint's gone warm."
        expect: {act: ask_why}
      - say: "It tastes like dishwater."
        expect: {act: ask_solvable}
      - say: "Aye, easy."
        expect: {act: ask_solution}
      - say: "Ask for a cold one from the back fridge."
        expect: {act: learned}
  - speaker: Ellie
    day: 2
    turns:
      - say: "My beer has gone all warm."
        expect: {act: suggest, matches: "fridge"}
      - say: "Cheers, that's great."
        expect: {act: welcome}
  - speaker: Dev
    day: 3
    turns:
      - say: "My beer's gone flat."
        expect: {not_act: suggest, not_matches: "fridge"}
expect_knowledge:
  - {problem: "pint has gone warm", cause: "tastes like dishwater", solution: "ask for a cold one from the back fridge"}
