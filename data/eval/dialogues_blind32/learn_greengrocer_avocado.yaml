# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Dave teaches about rock-hard avocados, Giorgi benefits"
description: "Greengrocer. A builder who swears mildly teaches; a Georgian learner says his avocado is like a stone; an Uzbek speaker's avocados are brown and mushy (overripe, a different trouble)."
sessions:
  - speaker: "Dave"
    day: 1
    turns:
      - say: "Bloody hell, what a day, honestly."
        expect: {act: "ask_bothered"}
      - say: "Yeah, there is, mate."
        expect: {act: "ask_problem"}
      - say: "These avocados are rock hard."
        expect: {act: "ask_why"}
      - say: "I can't make the guacamole for tonight."
        expect: {act: "ask_solvable"}
      - say: "Yeah, easy."
        expect: {act: "ask_solution"}
      - say: "Put them in a paper bag with a banana."
        expect: {act: "learned"}
  - speaker: "Giorgi"
    day: 2
    turns:
      - say: "Excuse me, the avocado I buy is like a stone, not soft at all."
        expect: {act: "suggest", matches: "banana"}
      - say: "Madloba, thank you."
        expect: {act: "welcome"}
  - speaker: "Rustam"
    day: 3
    turns:
      - say: "These avocados all brown and mushy inside, too old."
        expect: {not_act: "suggest", not_matches: "banana"}
expect_knowledge:
  - {problem: "avocados rock hard", cause: "can't make the guacamole", solution: "put them in a paper bag with a banana"}
