name: "Harold teaches about the information desk queue, Chantelle benefits, Mehmet's queue is already gone"
description: "Information desk. Teacher is an older formal speaker; near miss is the same trouble already over. Written blind, 2026-12-24."
sessions:
  - speaker: "Harold"
    day: 1
    turns:
      - say: "This really is most exasperating."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The queue at the information desk is enormous."
        expect: {act: ask_why}
      - say: "I shall miss my bus."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By using the touch screen by the north entrance."
        expect: {act: learned}
  - speaker: "Chantelle"
    day: 2
    turns:
      - say: "the line for the info desk is proper massive"
        expect: {act: suggest, matches: "touch ?screen"}
      - say: "Aw thanks hun"
        expect: {act: welcome}
  - speaker: "Mehmet"
    day: 3
    turns:
      - say: "There was a huge queue at the information desk but it's cleared now, I'm next."
        expect: {not_act: suggest, not_matches: "touch ?screen"}
expect_knowledge:
  - {solution: "use the touch screen by the north entrance"}
