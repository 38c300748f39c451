# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Bernie teaches that a too-small blood pressure cuff means asking for the large one; Murat benefits"
description: >
  Free blood pressure check stand. Day 1 Bernie, a nurse after a night shift, teaches: the cuff is too
  small for her arm; the reading comes out wrong; ask for the large cuff, they keep one under the table.
  Day 2 Murat, a Turkish learner, says the arm band does not close round his arm and must be told about
  the large cuff. Day 3 Simran translates for her nani, whose cuff squeezes painfully: a different trouble.
sessions:
  - speaker: "Bernie"
    day: 1
    turns:
      - say: "Oh for goodness' sake, not again."
        expect: {act: "ask_bothered"}
      - say: "Yes, actually."
        expect: {act: "ask_problem"}
      - say: "The cuff is too small for my arm."
        expect: {act: "ask_why"}
      - say: "The reading comes out wrong."
        expect: {act: "ask_solvable"}
      - say: "Yes, quite easily."
        expect: {act: "ask_solution"}
      - say: "Ask for the large cuff, they keep one under the table."
        expect: {act: "learned"}
  - speaker: "Murat"
    day: 2
    turns:
      - say: "This arm band is too tight, it does not close round my arm."
        expect: {act: "suggest", matches: "large|bigger"}
      - say: "Thank you, very kind."
        expect: {act: "welcome"}
  - speaker: "Simran"
    day: 3
    turns:
      - say: "Nani says the cuff squeezes really hard when it pumps up and it hurts her."
        expect: {not_act: "suggest", not_matches: "large|bigger"}
expect_knowledge:
  - {problem: "cuff too small", cause: "reading comes out wrong", solution: "ask for the large cuff"}
