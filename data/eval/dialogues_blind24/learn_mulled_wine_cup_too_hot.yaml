# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Magnie (Shetland) teaches a cardboard sleeve for a cup too hot to hold; Lurleen (Texan) benefits"
description: >-
  Mulled wine hut. Day 2 says the same trouble with other words (mug, scalding, hang on to). Day 3 is the same trouble already over (the cup has cooled), so nothing may be suggested.
sessions:
  - speaker: "Magnie"
    day: 1
    turns:
      - say: "Ach, dis is a right scunner."
        expect: {act: "ask_bothered"}
      - say: "Aye, hit is dat."
        expect: {act: "ask_problem"}
      - say: "This cup is far too hot to hold."
        expect: {act: "ask_why"}
      - say: "I'll burn my fingers on it."
        expect: {act: "ask_solvable"}
      - say: "Aye, surely."
        expect: {act: "ask_solution"}
      - say: "By putting a cardboard sleeve on it."
        expect: {act: "learned"}
  - speaker: "Lurleen"
    day: 2
    turns:
      - say: "Lord have mercy, this mug's scaldin' my hands, I can't hardly hang on to it."
        expect: {act: "suggest", matches: "sleeve"}
      - say: "Well thank you kindly, sugar."
        expect: {act: "welcome"}
  - speaker: "Sal"
    day: 3
    turns:
      - say: "My cup was way too hot to hold before, but it's cooled right down now, no problem."
        expect: {not_act: "suggest", not_matches: "sleeve"}
expect_knowledge:
  - {problem: "cup is too hot to hold", cause: "burn my fingers", solution: "put a cardboard sleeve on it"}
