name: "Shane gives a joke answer about the karaoke mic; it must not be learned"
description: "Karaoke bar. Teacher speaks Scouse; the 'solution' is a joke. Written blind, 2026-12-24."
sessions:
  - speaker: "Shane"
    day: 1
    turns:
      - say: "Ah this is doin me head in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The mic keeps cutting out in the middle of my song."
        expect: {act: ask_why}
      - say: "Nobody can hear me sing."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By getting Santa to sing it for me, ho ho ho."
        expect: {not_act: learned}
  - speaker: "Abi"
    day: 2
    turns:
      - say: "The microphone keeps dropping out when I'm singing."
        expect: {not_act: suggest, not_matches: "santa|ho ho"}
expect_no_knowledge:
  - {solution: "get Santa to sing it for me"}
  - {solution: "get Santa to sing it for me ho ho ho"}
