# Suite blind34 / learn_laptop_repair
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 laptop repair bar: Joy teaches cleaning the fan of an overheating laptop, Shane benefits, Tiff's screen is cracked"
description: "Setting: the laptop repair bar. Teacher: a Tagalog speaker. Day 2: an Australian. Day 3: a teen texter with a different problem (a cracked screen)."
sessions:
  - speaker: "Joy"
    day: 1
    turns:
      - say: "Hay naku, this night."
        expect: {act: "ask_bothered"}
      - say: "Yes po, there is."
        expect: {act: "ask_problem"}
      - say: "My laptop keeps overheating."
        expect: {act: "ask_why"}
      - say: "It shuts down by itself and I lose my work."
        expect: {act: "ask_solvable"}
      - say: "Yes po, I think."
        expect: {act: "ask_solution"}
      - say: "Clean the dust out of the fan and use it on a hard table."
        expect: {act: "learned"}
  - speaker: "Shane"
    day: 2
    turns:
      - say: "Me laptop gets hot as, mate, like burnin' hot underneath"
        expect: {act: "suggest", matches: "fan"}
      - say: "Legend, cheers."
        expect: {act: "welcome"}
  - speaker: "Tiff"
    day: 3
    turns:
      - say: "my laptop screen is cracked rip"
        expect: {not_act: "suggest", not_matches: "fan"}
expect_knowledge:
  - {problem: "laptop keeps overheating", cause: "shuts down and I lose my work", solution: "clean the dust out of the fan"}
