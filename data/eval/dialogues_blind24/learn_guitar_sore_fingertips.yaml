# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Dwayne (Texan) teaches lighter gauge strings for fingertips hurt by steel strings; Kyle (dyslexic) benefits"
description: >-
  Guitar shop. Day 2 is misspelt ("finger tips are realy sore from the gitar strings"). Day 3 is sore fingers from something else (shopping bags).
sessions:
  - speaker: "Dwayne"
    day: 1
    turns:
      - say: "Well ain't this just the pits."
        expect: {act: "ask_bothered"}
      - say: "Yes sir, it sure is."
        expect: {act: "ask_problem"}
      - say: "These steel strings hurt my fingertips."
        expect: {act: "ask_why"}
      - say: "I can't practise for more than ten minutes."
        expect: {act: "ask_solvable"}
      - say: "Reckon so."
        expect: {act: "ask_solution"}
      - say: "By switching to lighter gauge strings."
        expect: {act: "learned"}
  - speaker: "Kyle"
    day: 2
    turns:
      - say: "my finger tips are realy sore from the gitar strings"
        expect: {act: "suggest", matches: "lighter|gauge"}
      - say: "nice one thanks"
        expect: {act: "welcome"}
  - speaker: "Ji-woo"
    day: 3
    turns:
      - say: "My fingers are very sore from carrying the shopping bags."
        expect: {not_act: "suggest", not_matches: "lighter|gauge"}
expect_knowledge:
  - {problem: "steel strings hurt my fingertips", cause: "can't practise", solution: "switch to lighter gauge strings"}
