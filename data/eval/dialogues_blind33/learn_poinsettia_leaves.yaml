# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Oyuna teaches that a poinsettia dropping leaves wants keeping out of draughts; Mark benefits"
description: "Plant nursery stall. A Mongolian speaker teaches; a dad with a stroppy toddler says the red Christmas plant is shedding on the carpet; a goth teenager's poinsettia stopped shedding last week, trouble already over."
sessions:
  - speaker: "Oyuna"
    day: 1
    turns:
      - say: "Ah, this is a bad evening for me."
        expect: {act: ask_bothered}
      - say: "Yes, there is."
        expect: {act: ask_problem}
      - say: "The leaves of my poinsettia keep falling off."
        expect: {act: ask_why}
      - say: "It will be only bare sticks before New Year."
        expect: {act: ask_solvable}
      - say: "Yes, maybe possible."
        expect: {act: ask_solution}
      - say: "Keep it away from cold draughts by the door."
        expect: {act: learned}
  - speaker: "Mark"
    day: 2
    turns:
      - say: "No Alfie, put that DOWN. Sorry. The red Christmas plant we got last week is shedding all its leaves on the carpet."
        expect: {act: suggest, matches: "draught"}
      - say: "Cheers, thanks for that."
        expect: {act: welcome}
  - speaker: "Raven"
    day: 3
    turns:
      - say: "ugh my poinsettia was shedding leaves all over last week but it stopped, its fine now, whatever"
        expect: {not_act: suggest, not_matches: "draught"}
expect_knowledge:
  - {problem: "poinsettia leaves keep falling off", cause: "bare sticks before New Year", solution: "keep it away from cold draughts"}
