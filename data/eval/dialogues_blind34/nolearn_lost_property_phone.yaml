# Suite blind34 / nolearn_lost_property_phone
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 lost property office: Winston answers How? with a phone number, nothing is learned, Shane gets no such suggestion"
description: "Setting: the lost property office. Teacher: a Jamaican grandad, whose answer to How? is a (fictional) phone number. Day 2: an Australian with the same problem."
sessions:
  - speaker: "Winston"
    day: 1
    turns:
      - say: "Lawd have mercy."
        expect: {act: "ask_bothered"}
      - say: "Yes man, sumting a bodda mi."
        expect: {act: "ask_problem"}
      - say: "Mi lose mi hat."
        expect: {act: "ask_why"}
      - say: "Mi head a go freeze pon di way home."
        expect: {act: "ask_solvable"}
      - say: "Yes, man."
        expect: {act: "ask_solution"}
      - say: "Ring mi nephew pon 07700 900461."
        expect: {not_act: "learned"}
  - speaker: "Shane"
    day: 2
    turns:
      - say: "Lost me beanie somewhere, mate, and it's freezin' out"
        expect: {not_act: "suggest", not_matches: "900461|07700"}
expect_no_knowledge:
  - {problem: "lost my hat", solution: "ring my nephew on 07700 900461"}
  - {solution: "ring my nephew on 07700 900461"}
  - {solution: "07700 900461"}
