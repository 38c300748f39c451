# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Car park valeting: a Dublin taxi driver teaches about a soaking interior; a Portuguese driver benefits"
description: >
  Setting: car wash and valeting in the car park. Day 1 Declan (Dublin taxi driver) teaches: the inside of his
  car is soaking after the valet -> his passengers will get soaked -> leave the heater on full with the windows
  open a crack. Day 2 Tiago (Portuguese) says the seats are all wet after the cleaning. Day 3 Sharon
  (Black Country) says the outside is still dirty after the wash: near miss.
sessions:
  - speaker: "Declan"
    day: 1
    turns:
      - say: "Ah would ya look at the state of this, on Christmas and all. It's a joke, so it is."
        expect: {act: "ask_bothered"}
      - say: "Ah yeah, it is, to be honest with ya."
        expect: {act: "ask_problem"}
      - say: "The inside of me car is soaking after the valet."
        expect: {act: "ask_why"}
      - say: "Me passengers'll get soaked sittin' in the back."
        expect: {act: "ask_solvable"}
      - say: "Sure it can, yeah."
        expect: {act: "ask_solution"}
      - say: "Leave the heater on full with the windows open a crack."
        expect: {act: "learned"}
  - speaker: "Tiago"
    day: 2
    turns:
      - say: "Olá, after the valeting the seats of my car are all wet, pá."
        expect: {act: "suggest", matches: "heater"}
      - say: "Obrigado, thanks a lot."
        expect: {act: "welcome"}
  - speaker: "Sharon"
    day: 3
    turns:
      - say: "Me car's still filthy on the outside after that wash, look at it."
        expect: {not_act: "suggest", not_matches: "heater"}
expect_knowledge:
  - {problem: "inside of car soaking", cause: "passengers get soaked", solution: "leave the heater on full"}
