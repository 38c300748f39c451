name: Omar has a splitting headache; Claire's head hurts; sore feet are something else
sessions:
  - speaker: Omar
    turns:
      - say: I've got a splitting headache.
        expect: {act: ask_why}
      - say: i cant think straight
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Take a paracetamol, the pharmacy sells them.
        expect: {act: learned}
  - speaker: Claire
    day: 2
    turns:
      - say: My head really hurts.
        expect: {act: suggest, matches: "paracetamol"}
      - say: Cheers.
        expect: {act: welcome}
  - speaker: Dev
    day: 3
    turns:
      - say: My feet really hurt.
        expect: {not_act: suggest, not_matches: "paracetamol"}
