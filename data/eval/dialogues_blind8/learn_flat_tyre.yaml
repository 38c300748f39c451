name: "Callum teaches the robot about a flat bike tyre; Ines gets the suggestion; Ray's saddle is stolen"
description: >
  Blind suite (written 24 December 2026). Bike racks. Day 2 describes the flat tyre without the
  words "flat" or "tyre"; day 3 is a different bike problem a pump cannot fix.
sessions:
  - speaker: Callum
    day: 1
    turns:
      - say: "honestly so annoying"
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "My bike has a flat tyre."
        expect: {act: ask_why}
      - say: "I can't cycle home."
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By using the free pump next to the bike racks."
        expect: {act: learned}
  - speaker: Ines
    day: 2
    turns:
      - say: "my back wheel's gone totally soft, there's no air in it at all"
        expect: {act: suggest, matches: "pump"}
      - say: "Thanks so much."
        expect: {act: welcome}
  - speaker: Ray
    day: 3
    turns:
      - say: "some idiot's nicked the saddle off my bike"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "use the free pump next to the bike racks"}
