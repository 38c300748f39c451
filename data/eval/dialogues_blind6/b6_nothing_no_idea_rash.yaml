name: Kirsty has no idea how to treat the baby's rash; Tariq's baby with a rash gets no suggestion
description: Blind set 6. "No idea" as the solution must not be learned as one.
sessions:
  - speaker: Kirsty
    turns:
      - say: "the baby's got a red rash all over her cheeks"
        expect: {act: ask_why}
      - say: "she keeps scratching at it and crying"
        expect: {act: ask_solvable}
      - say: "I'd have thought so"
        expect: {not_act: learned}
      - say: "honestly I haven't got a clue, that's why I'm asking you"
        expect: {not_act: learned}
  - speaker: Tariq
    day: 2
    turns:
      - say: "my baby's face is all red and rashy"
        expect: {not_act: suggest, not_matches: "clue|asking"}
