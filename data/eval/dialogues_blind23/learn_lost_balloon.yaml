# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Akosua teaches that a flown-off balloon is replaced by the balloon man; Niamh benefits"
description: >
  Balloon modeller. Day 1 Akosua (Ghanaian) teaches: her son's balloon has floated away to the ceiling;
  he won't stop crying; ask the balloon man to make him a new one.
  Day 2 Niamh (Northern Irish) says her wee fella's balloon is away up to the roof and must be told to ask
  the balloon man. Day 3 Hoa, a Vietnamese learner, has balloons that keep popping: not the same trouble.
sessions:
  - speaker: "Akosua"
    day: 1
    turns:
      - say: "Ei! Today is not my day at all."
        expect: {act: "ask_bothered"}
      - say: "Yes please."
        expect: {act: "ask_problem"}
      - say: "My son's balloon has floated away to the ceiling."
        expect: {act: "ask_why"}
      - say: "He won't stop crying."
        expect: {act: "ask_solvable"}
      - say: "Yes, sure."
        expect: {act: "ask_solution"}
      - say: "Ask the balloon man to make him a new one."
        expect: {act: "learned"}
  - speaker: "Niamh"
    day: 2
    turns:
      - say: "Our wee fella's let go of his balloon and it's away up to the roof."
        expect: {act: "suggest", matches: "balloon man|new one"}
      - say: "Ah, thanks a million."
        expect: {act: "welcome"}
  - speaker: "Hoa"
    day: 3
    turns:
      - say: "My son balloon keep popping, this is the third one already."
        expect: {not_act: "suggest", not_matches: "balloon man|new one"}
expect_knowledge:
  - {problem: "balloon floated away", cause: "won't stop crying", solution: "ask the balloon man to make a new one"}
