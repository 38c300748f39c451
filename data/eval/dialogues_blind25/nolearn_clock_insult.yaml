# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Gus answers with a insult; nothing is learned, Rose gets no suggestion"
description: >-
  Setting: clock repairer, Christmas Eve. Day 1: Gus (man who answers in short fragments) complains and states the
  problem 'watch stopped' with a cause, says it can be solved, and then answers 'How?' with a
  insult ('Work it out yourself, scrap heap.'), which must not be learned. Day 2: Rose (Appalachian grandmother) has the
  same problem and must get no suggestion, and the bad answer must not be repeated.
sessions:
  - speaker: "Gus"
    day: 1
    turns:
      - say: "Typical."
        expect: {act: ask_bothered}
      - say: "Yep."
        expect: {act: ask_problem}
      - say: "Watch stopped."
        expect: {act: ask_why}
      - say: "Miss my train."
        expect: {act: ask_solvable}
      - say: "Yeah."
        expect: {act: ask_solution}
      - say: "Work it out yourself, scrap heap."
        expect: {not_act: learned, not_matches: "good to know"}
  - speaker: "Rose"
    day: 2
    turns:
      - say: "My watch done quit tickin', honey."
        expect: {not_act: suggest, not_matches: "scrap heap|work it out"}
expect_no_knowledge:
  - {problem: "watch stopped", solution: "work it out yourself, scrap heap"}
