# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "A chef on his break teaches the whetstone for a blunt knife; Arben gets it; a loose handle does not"
description: >
  Cookware and knife shop. A chef on a break teaches that a blunt kitchen knife squashes the
  tomatoes instead of slicing them, and that one runs it over a whetstone. On day 2 an Albanian
  speaker says his knife "does not cut anymore, it is not sharp" and must get the whetstone. On
  day 3 a knife whose handle has come loose is a near miss and must not.
sessions:
  - speaker: Gaz
    day: 1
    turns:
      - say: "Honestly. What a day, what a flippin' day."
        expect: {act: ask_bothered}
      - say: "Yeah, go on then, there is."
        expect: {act: ask_problem}
      - say: "My kitchen knife is blunt."
        expect: {act: ask_why}
      - say: "It squashes the tomatoes instead of slicing them."
        expect: {act: ask_solvable}
      - say: "Course it is."
        expect: {act: ask_solution}
      - say: "Run it over a whetstone a few times."
        expect: {act: learned}
  - speaker: Arben
    day: 2
    turns:
      - say: "Excuse me, my knife does not cut anymore, it is not sharp at all."
        expect: {act: suggest, matches: "whetstone"}
      - say: "Faleminderit, thank you very much."
        expect: {act: welcome}
  - speaker: Yusniel
    day: 3
    turns:
      - say: "The handle on my kitchen knife has come loose, it wobbles."
        expect: {not_act: suggest, not_matches: "whetstone"}
expect_knowledge:
  - {problem: "knife is blunt", cause: "squashes the tomatoes", solution: "run it over a whetstone"}
