# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Agnes teaches about the icy footbridge, Leanne benefits"
description: "The footbridge to the train station. A Dundee grandmother teaches; a Sunderland nurse calls the bridge a skating rink; a Cork hurler says it was icy but has been gritted (trouble over)."
sessions:
  - speaker: "Agnes"
    day: 1
    turns:
      - say: "Och, this is a right scunner o' a night."
        expect: {act: "ask_bothered"}
      - say: "Aye, there is, son."
        expect: {act: "ask_problem"}
      - say: "The footbridge to the station is icy."
        expect: {act: "ask_why"}
      - say: "I'll slip and break my hip."
        expect: {act: "ask_solvable"}
      - say: "Aye, I'd say so."
        expect: {act: "ask_solution"}
      - say: "Hold on to the handrail and keep to the gritted side."
        expect: {act: "learned"}
  - speaker: "Leanne"
    day: 2
    turns:
      - say: "Eeh, that bridge ower to the trains is like a skating rink the neet, pet."
        expect: {act: "suggest", matches: "handrail"}
      - say: "Ta, pet, that's canny."
        expect: {act: "welcome"}
  - speaker: "Donal"
    day: 3
    turns:
      - say: "The footbridge was fierce icy earlier, but sure they've gritted it now, grand job."
        expect: {not_act: "suggest", not_matches: "handrail"}
expect_knowledge:
  - {problem: "footbridge to the station is icy", cause: "slip and break my hip", solution: "hold on to the handrail"}
