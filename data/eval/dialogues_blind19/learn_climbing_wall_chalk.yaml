# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Climbing wall: sweaty hands, rub chalk on them"
description: "Dylan (Welsh valleys) teaches that sweaty hands make you slip off the holds and chalk fixes it; Mei (Singaporean English) gets the tip; Oskar's dry, cracked hands are a different problem."
sessions:
  - speaker: Dylan
    day: 1
    turns:
      - say: "Duw, this is doing my head in, mun."
        expect: {act: ask_bothered}
      - say: "Aye, it is."
        expect: {act: ask_problem}
      - say: "My hands are all sweaty."
        expect: {act: ask_why}
      - say: "I keep slipping off the holds."
        expect: {act: ask_solvable}
      - say: "Yeah, course it is."
        expect: {act: ask_solution}
      - say: "Rub some chalk on your hands."
        expect: {act: learned}
  - speaker: Mei
    day: 2
    turns:
      - say: "Aiyo, my hands so sweaty one."
        expect: {act: suggest, matches: "chalk"}
      - say: "Thank you ah!"
        expect: {act: welcome}
  - speaker: Oskar
    day: 3
    turns:
      - say: "My hands are really dry and cracked from the cold."
        expect: {not_act: suggest, not_matches: "chalk"}
expect_knowledge:
  - {problem: "hands are sweaty", cause: "keep slipping off the holds", solution: "rub chalk on your hands"}
