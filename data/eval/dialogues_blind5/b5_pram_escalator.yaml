name: Hannah can't take the pram up the broken escalator, Chloe with a buggy gets the lift; Gary's broken pushchair does not
description: Blind set 5. Accessibility with a pram; the near miss is a pushchair that is itself broken.
sessions:
  - speaker: Hannah
    turns:
      - say: "Hiya"
        expect: {not_act: [learned, suggest, ask_why]}
      - say: "the escalator's broken and I've got the pram"
        expect: {act: ask_why}
      - say: "can't get up to the first floor with it"
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "use the lift next to the car park entrance"
        expect: {act: learned}
  - speaker: Chloe
    day: 2
    turns:
      - say: "Escalator's out of order and I've got a buggy"
        expect: {act: suggest, matches: "lift"}
  - speaker: Gary
    day: 2
    turns:
      - say: "The wheel's come off my pushchair"
        expect: {not_act: suggest, not_matches: "lift"}
