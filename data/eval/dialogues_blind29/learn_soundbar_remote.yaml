# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Jürgen teaches new batteries for a dead sound bar remote, Miss Gloria benefits
description: >
  TV and sound bar wall. Day 1 a German speaker teaches that the sound bar remote does not
  work, so he cannot turn the volume down, and that the batteries must be changed. Day 2 a
  Jamaican grandmother says the remote "won't work". Day 3 a Belfast teenager cannot FIND the
  remote (a different problem): no suggestion of batteries.
sessions:
  - speaker: Jürgen
    day: 1
    turns:
      - say: "Ach, this is really irritating."
        expect: {act: ask_bothered}
      - say: "Yes, actually, there is something."
        expect: {act: ask_problem}
      - say: "The remote for the sound bar does not work."
        expect: {act: ask_why}
      - say: "I cannot turn the volume down."
        expect: {act: ask_solvable}
      - say: "Yes, it is possible."
        expect: {act: ask_solution}
      - say: "You must change the batteries."
        expect: {act: learned}
  - speaker: Gloria
    day: 2
    turns:
      - say: "Lawd, di sound bar remote won't work, mi press it an' press it an' nutten happen."
        expect: {act: suggest, matches: "batter"}
      - say: "Thank yuh, mi dear."
        expect: {act: welcome}
  - speaker: Siobhan
    day: 3
    turns:
      - say: "I can't find the remote for the sound bar anywhere, so I can't."
        expect: {not_act: suggest, not_matches: "batter"}
expect_knowledge:
  - {problem: "the sound bar remote does not work", cause: "cannot turn the volume down", solution: "change the batteries"}
