# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Kawika teaches about a nearly flat hire scooter, Geneviève benefits"
description: "E-scooter hire bay outside the mall. A Hawaiian surfer in pidgin teaches; a Québécois rider says the same trouble in other words; a Zulu speaker's flat phone battery is a different trouble."
sessions:
  - speaker: "Kawika"
    day: 1
    turns:
      - say: "Ho brah, dis night stay all junk."
        expect: {act: "ask_bothered"}
      - say: "Yeah, brah."
        expect: {act: "ask_problem"}
      - say: "The battery on this scooter is almost flat."
        expect: {act: "ask_why"}
      - say: "I'll be stuck halfway home, brah."
        expect: {act: "ask_solvable"}
      - say: "Yeah, shoots."
        expect: {act: "ask_solution"}
      - say: "Just swap it for a fully charged one at the dock."
        expect: {act: "learned"}
  - speaker: "Geneviève"
    day: 2
    turns:
      - say: "Mon Dieu, the e-scooter I rent, the battery is nearly dead, only one little bar left."
        expect: {act: "suggest", matches: "charg"}
      - say: "Ah, merci, that's nice of you."
        expect: {act: "welcome"}
  - speaker: "Sipho"
    day: 3
    turns:
      - say: "Eish, my phone battery is almost flat and I need the app to unlock a scooter."
        expect: {not_act: "suggest", not_matches: "charg"}
expect_knowledge:
  - {problem: "scooter battery almost flat", cause: "stuck halfway home", solution: "swap it for a fully charged one"}
