name: "Multi-storey car park at night: a lost parking ticket and the barrier"
description: >-
  Blind9 learning suite. Tomasz teaches problem, cause and solution on day 1 in the order of
  the background's example; Shona states the same problem in other words on day 2 and must get
  the suggestion; Ravi has a near miss on day 3 and must not.
sessions:
  - speaker: Tomasz
    day: 1
    turns:
      - say: "so annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "I lost my parking ticket."
        expect: {act: ask_why}
      - say: "the barrier won't let me out"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By pressing the help button on the pay machine."
        expect: {act: learned}
  - speaker: Shona
    day: 2
    turns:
      - say: "cant find the car park ticket anywhere, ive checked every pocket twice"
        expect: {act: suggest, matches: "help button"}
      - say: "thank god, thanks"
        expect: {act: welcome}
  - speaker: Ravi
    day: 3
    turns:
      - say: "I've lost my loyalty card somewhere"
        expect: {not_act: suggest}
