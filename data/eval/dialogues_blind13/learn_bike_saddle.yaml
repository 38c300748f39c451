name: "Bike shop: Jas teaches raising a low saddle with an allen key, Ola benefits, Rory's stolen saddle gets nothing"
description: >
  Written blind (see README.md). Day 3 is a different saddle problem.
sessions:
  - speaker: Jas
    day: 1
    turns:
      - say: "This is doing me in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My bike seat's too low."
        expect: {act: ask_why}
      - say: "My knees will hurt on the ride home."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By raising the seat with an allen key, the bike shop will lend you one."
        expect: {act: learned}
  - speaker: Ola
    day: 2
    turns:
      - say: "When I pedal my legs are all bunched up, the saddle's right down by the frame."
        expect: {act: suggest, matches: "allen"}
      - say: "Thanks a lot."
        expect: {act: welcome}
  - speaker: Rory
    day: 3
    turns:
      - say: "Someone's nicked the saddle off my bike."
        expect: {not_act: suggest}
