name: "blind11: Stan teaches about \"The spare key they cut me won't turn in my lock.\"; Kelly benefits, Wendy (near miss) does not"
description: "Written blind on 2026-12-24. Setting: key-cutting and locksmith kiosk. Teacher: Stan, who walks with a stick. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Stan"
    day: 1
    turns:
      - say: "Oh, brilliant. Just brilliant."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The spare key they cut me won't turn in my lock."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I won't be able to get into my flat."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By taking it back with the original so they can cut it again."
        expect: {act: learned}
  - speaker: "Kelly"
    day: 2
    turns:
      - say: "This new copy of my front door key just doesn't work."
        expect: {act: suggest, matches: "original"}
  - speaker: "Wendy"
    day: 3
    turns:
      - say: "I've lost my house keys."
        expect: {not_act: suggest}
