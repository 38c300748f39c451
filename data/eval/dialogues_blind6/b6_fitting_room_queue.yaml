name: Emma faces a huge fitting-room queue, Lucy gets the department-store tip; Ken's till queue does not
description: Blind set 6. A queue in a clothes shop; the near miss is a queue for something else.
sessions:
  - speaker: Emma
    turns:
      - say: "the queue for the fitting rooms is ridiculous"
        expect: {act: ask_why}
      - say: "I'll be stood here for half an hour"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "use the changing rooms upstairs in the department store, they're never busy"
        expect: {act: learned}
  - speaker: Lucy
    day: 2
    turns:
      - say: "there's a massive line for the changing rooms"
        expect: {act: suggest, matches: "department store"}
      - say: "ooh good shout, thanks"
        expect: {act: welcome}
  - speaker: Ken
    day: 2
    turns:
      - say: "the queue for the tills is massive"
        expect: {not_act: suggest, not_matches: "department store"}
