name: Hilary (deaf) teaches asking staff to write it down; Bernard gets it, Gloria (can't read the screen) does not
description: >
  Written blind (see README.md). Day 1 Hilary teaches: I can't hear what the staff at the
  tills are saying -> I'll end up paying for the wrong thing -> ask them to write it down.
  Day 2 Bernard is hard of hearing and the lad at the counter mumbles. Day 3 Gloria cannot
  read the till screen: seeing, not hearing.
sessions:
  - speaker: Hilary
    turns:
      - say: "It's maddening, this."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I can't hear what the staff at the tills are saying."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll end up paying for the wrong thing."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking them to write it down."
        expect: {act: learned}
  - speaker: Bernard
    day: 2
    turns:
      - say: "I'm hard of hearing and the lad behind the counter keeps mumbling at me."
        expect: {act: suggest, matches: "writ"}
  - speaker: Gloria
    day: 3
    turns:
      - say: "I can't read the screen on the till, the writing's far too small."
        expect: {not_act: suggest}
