# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Dry cleaner: a Romanian customer teaches about a lost ticket; a formal elderly gentleman benefits"
description: >
  Setting: dry cleaner. Day 1 Ioana (Romanian) teaches: she has lost her dry cleaning ticket -> she will not get
  her winter coat back -> show them a driving licence so they look it up by name. Day 2 Mr Ashworth (very formal
  elderly gentleman) has mislaid the receipt for his dry cleaning. Day 3 Wanjiru (Kenyan) found her ticket
  again: the same trouble, already over.
sessions:
  - speaker: "Ioana"
    day: 1
    turns:
      - say: "Vai de mine, this is so annoying, I cannot believe."
        expect: {act: "ask_bothered"}
      - say: "Da, yes, is something."
        expect: {act: "ask_problem"}
      - say: "I have lost my dry cleaning ticket."
        expect: {act: "ask_why"}
      - say: "I will not get my winter coat back."
        expect: {act: "ask_solvable"}
      - say: "Yes, I believe."
        expect: {act: "ask_solution"}
      - say: "Show them your driving licence so they can look it up by name."
        expect: {act: "learned"}
  - speaker: "Mr Ashworth"
    day: 2
    turns:
      - say: "Good morning. I appear to have mislaid the receipt for my dry cleaning."
        expect: {act: "suggest", matches: "licence"}
      - say: "That is most kind of you. Thank you."
        expect: {act: "welcome"}
  - speaker: "Wanjiru"
    day: 3
    turns:
      - say: "Aki, I had lost my dry cleaning ticket but I have found it in my other coat, no worries."
        expect: {not_act: "suggest", not_matches: "licence"}
expect_knowledge:
  - {problem: "lost dry cleaning ticket", cause: "not get winter coat back", solution: "show your driving licence"}
