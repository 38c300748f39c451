name: Lauren complains about the till queue but leaves for her bus midway; nothing is learned and Mo gets no suggestion
description: Blind set 5. A goodbye in the middle of the learning dialogue ends it without a solution.
sessions:
  - speaker: Lauren
    turns:
      - say: "the queue for the tills is massive"
        expect: {act: ask_why}
      - say: "my bus goes in ten minutes"
        expect: {act: ask_solvable}
      - say: "oh sod it, that's my bus, gotta run, bye!"
        expect: {act: goodbye, not_act: learned}
  - speaker: Mo
    day: 2
    turns:
      - say: "This queue for the checkout is enormous"
        expect: {not_act: suggest}
