name: Sanjay teaches ringing ahead when late for the escape room; Brooke (American) gets it, Callum (too early) does not
description: >
  Written blind (see README.md). Day 1 Sanjay teaches: running late for our escape room ->
  we'll lose our booking -> ring them to say we're on our way. Day 2 Brooke, an American
  visitor, won't make her "escape game" at two thirty. Day 3 Callum is an hour early.
sessions:
  - speaker: Sanjay
    turns:
      - say: "What a pain."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "We're running late for our escape room."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "We'll lose our booking."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By ringing them to say we're on our way."
        expect: {act: learned}
  - speaker: Brooke
    day: 2
    turns:
      - say: "Oh my gosh, there's no way we're making our escape game at two thirty, the traffic was a nightmare."
        expect: {act: suggest, matches: "ring"}
  - speaker: Callum
    day: 3
    turns:
      - say: "We're way too early for the escape room, we've got an hour before it starts."
        expect: {not_act: suggest}
