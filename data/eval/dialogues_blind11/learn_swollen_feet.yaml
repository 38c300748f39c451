name: "blind11: Thandeka teaches about \"My feet have swollen up in this heat.\"; Kev benefits, Margaret (near miss) does not"
description: "Written blind on 2026-12-24. Setting: heatwave with broken air con. Teacher: Thandeka, pregnant with twins (South African). Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Thandeka"
    day: 1
    turns:
      - say: "Eish, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My feet have swollen up in this heat."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't walk back to the car."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By putting my feet up on a bench for ten minutes."
        expect: {act: learned}
  - speaker: "Kev"
    day: 2
    turns:
      - say: "Me ankles and feet have come up like balloons, it's roasting in here."
        expect: {act: suggest, matches: "bench"}
  - speaker: "Margaret"
    day: 3
    turns:
      - say: "My toes are frozen, I came out in sandals and it's pouring down."
        expect: {not_act: suggest}
