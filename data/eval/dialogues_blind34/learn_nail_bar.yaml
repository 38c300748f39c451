# Suite blind34 / learn_nail_bar
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 nail bar: Mei Ling teaches the UV lamp for wet nails, Becky benefits, Farah has a broken nail"
description: "Setting: the nail bar. Teacher: a Singaporean speaking Singlish. Day 2: someone whose phone autocorrects wrongly. Day 3: an Urdu speaker with a different problem (a snapped nail)."
sessions:
  - speaker: "Mei Ling"
    day: 1
    turns:
      - say: "Alamak, like that also can ah."
        expect: {act: "ask_bothered"}
      - say: "Yah, got."
        expect: {act: "ask_problem"}
      - say: "My nails still wet."
        expect: {act: "ask_why"}
      - say: "Later I put on my jacket, sure smudge one."
        expect: {act: "ask_solvable"}
      - say: "Can one."
        expect: {act: "ask_solution"}
      - say: "Dry them under the UV lamp first."
        expect: {act: "learned"}
  - speaker: "Becky"
    day: 2
    turns:
      - say: "My nail polish hasn't set yer, it's all tacky still"
        expect: {act: "suggest", matches: "lamp"}
      - say: "Thanks so much!"
        expect: {act: "welcome"}
  - speaker: "Farah"
    day: 3
    turns:
      - say: "My nail is broken, it snapped in the car door"
        expect: {not_act: "suggest", not_matches: "lamp"}
expect_knowledge:
  - {problem: "nails still wet", cause: "smudge them", solution: "dry them under the UV lamp"}
