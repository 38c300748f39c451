name: Keith answers with a joke about his lost glasses; Val, who lost hers, gets no suggestion
description: Blind set 6. A joke as the solution must not be learned or passed on.
sessions:
  - speaker: Keith
    turns:
      - say: "I can't find my glasses anywhere"
        expect: {act: ask_why}
      - say: "I can't read a thing without them"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "just squint really hard and hope for the best haha"
        expect: {not_act: learned}
  - speaker: Val
    day: 2
    turns:
      - say: "I've lost my reading glasses"
        expect: {not_act: suggest, not_matches: "squint"}
