# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Kai teaches that an itchy cast wants cool air from a hairdryer; Aroha benefits"
description: >
  Indoor surf simulator. Day 1 Kai, a teenager with a broken arm, teaches: his cast is so itchy;
  he'll end up scratching it and wrecking it; blow cool air down it with a hairdryer.
  Day 2 Aroha (New Zealand) says her arm is prickling under the plaster and must be told about the hairdryer.
  Day 3 Tyler's cast got soaked on the wave: a different trouble, no hairdryer suggestion.
sessions:
  - speaker: "Kai"
    day: 1
    turns:
      - say: "ugh this is actually the worst"
        expect: {act: "ask_bothered"}
      - say: "yeah"
        expect: {act: "ask_problem"}
      - say: "my cast is so itchy"
        expect: {act: "ask_why"}
      - say: "gonna end up scratching it and wrecking it"
        expect: {act: "ask_solvable"}
      - say: "ya probably"
        expect: {act: "ask_solution"}
      - say: "blow cool air down it with a hairdryer"
        expect: {act: "learned"}
  - speaker: "Aroha"
    day: 2
    turns:
      - say: "My arm's prickling like mad under this plaster, eh."
        expect: {act: "suggest", matches: "hair ?dryer|cool air"}
      - say: "Chur, thanks heaps."
        expect: {act: "welcome"}
  - speaker: "Tyler"
    day: 3
    turns:
      - say: "my cast got soaked on the wave and now its all soggy"
        expect: {not_act: "suggest", not_matches: "hair ?dryer|cool air"}
expect_knowledge:
  - {problem: "cast itchy", cause: "scratching it", solution: "blow cool air down it with a hairdryer"}
