# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Zainab gives a non-answer about a refused insurance claim; nothing is learned"
description: "Insurance kiosk. A Sudanese learner answers 'How?' with a shrug of a non-answer; Mr Baptiste (Guyanese grandfather) with the same problem must not be told it."
sessions:
  # day 1, insurance kiosk: the would-be teacher
  - speaker: "Zainab"
    day: 1
    turns:
      - say: "This is very annoying, wallahi."
        expect: {act: ask_bothered}
      - say: "Yes, really."
        expect: {act: ask_problem}
      - say: "My phone insurance claim was refused."
        expect: {act: ask_why}
      - say: "I cannot buy a new phone."
        expect: {act: ask_solvable}
      - say: "Yes, I think yes."
        expect: {act: ask_solution}
      - say: "Mm, I don't know... maybe something, inshallah."
        expect: {not_act: learned}
  # day 2: another person with the same problem must not get the bad answer
  - speaker: "Mr Baptiste"
    day: 2
    turns:
      - say: "Dem insurance people turn down me claim for the phone, you know."
        expect: {not_act: suggest, not_matches: "inshallah|maybe something"}
expect_no_knowledge:
  - {problem: "phone insurance claim was refused", solution: "maybe something"}
  - {solution: "maybe something, inshallah"}
