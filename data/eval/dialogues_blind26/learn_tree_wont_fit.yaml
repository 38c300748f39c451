# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Gary teaches the roof rack for a tree that won't fit in the car; Dougie gets it in Doric; a leaning tree does not"
description: >
  Christmas tree sellers in the car park. A Liverpudlian teaches that when the tree won't fit in
  his car he'll have to leave it in the car park, and that one ties it on the roof rack. On day 2
  an Aberdonian says, in Doric, that his tree is too big for the motor and won't go in the boot.
  On day 3 a tree that won't stand up straight in its stand is a near miss.
sessions:
  - speaker: Gary
    day: 1
    turns:
      - say: "Ah, this is doin' me head in, this."
        expect: {act: ask_bothered}
      - say: "Yeah, there is, la."
        expect: {act: ask_problem}
      - say: "The tree won't fit in my car, like."
        expect: {act: ask_why}
      - say: "I'll have to leave it here in the car park."
        expect: {act: ask_solvable}
      - say: "Yeah, defo."
        expect: {act: ask_solution}
      - say: "Tie it on the roof rack."
        expect: {act: learned}
  - speaker: Dougie
    day: 2
    turns:
      - say: "Ma tree's ower big for the motor, it'll nae go in the boot."
        expect: {act: suggest, matches: "roof"}
      - say: "Cheers, min, that's grand."
        expect: {act: welcome}
  - speaker: Jonas
    day: 3
    turns:
      - say: "My tree won't stand up straight in the stand, it keeps leaning over."
        expect: {not_act: suggest, not_matches: "roof"}
expect_knowledge:
  - {problem: "tree won't fit in my car", cause: "leave it here", solution: "tie it on the roof rack"}
