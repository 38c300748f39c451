name: "blind14 DIY store: screws coming out of the wall, use wall plugs"
description: >-
  Written blind on 2026-12-24. Barry, a Brummie in the DIY and hardware store, teaches
  that screws coming out of the wall mean the shelf will fall down, and that wall
  plugs are the answer. On day 2 Aisha says her screws just spin round in the plaster
  and must be offered the wall plugs. On day 3 Phil has run out of screws, a
  different problem, and must not get them.
sessions:
  - speaker: Barry
    day: 1
    turns:
      - say: "Ar, this is doin' me head in, bab."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The screws keep coming out of the wall."
        expect: {act: ask_why}
      - say: "The shelf will fall down."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By using wall plugs."
        expect: {act: learned}
  - speaker: Aisha
    day: 2
    turns:
      - say: "I can't get these screws to hold in the plaster, they just spin round and round."
        expect: {act: suggest, matches: "plug"}
      - say: "Brilliant, thanks."
        expect: {act: welcome}
  - speaker: Phil
    day: 3
    turns:
      - say: "I've run out of screws halfway through building the wardrobe."
        expect: {not_act: suggest, not_matches: "plug"}
expect_knowledge:
  - {solution: "use wall plugs"}
