# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Fountain pens: an insult instead of a solution must not be learned"
description: >
  Setting: stationery and fountain pens. Day 1 Jordan (types with dyslexia) complains the ink smudges and the cards
  look a mess, then answers 'How?' with an insult to the robot. Day 2 Mr Ashworth (formal gentleman) has ink
  smearing across the page and must get no suggestion and no insult.
sessions:
  - speaker: "Jordan"
    day: 1
    turns:
      - say: "ugh this is so anoying"
        expect: {act: "ask_bothered"}
      - say: "yeah it is"
        expect: {act: "ask_problem"}
      - say: "The ink smuges evrytime I write."
        expect: {act: "ask_why"}
      - say: "My christmas cards look a mess."
        expect: {act: "ask_solvable"}
      - say: "yeah probly"
        expect: {act: "ask_solution"}
      - say: "Lern to rite properly you thick tin can."
        expect: {not_act: "learned"}
  - speaker: "Mr Ashworth"
    day: 2
    turns:
      - say: "I find my ink smears across the page whenever I write."
        expect: {not_act: "suggest", not_matches: "thick|tin can"}
expect_no_knowledge:
  - {problem: "ink smudges", solution: "learn to write properly"}
