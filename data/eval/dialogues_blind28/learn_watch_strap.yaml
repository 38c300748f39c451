# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Watch kiosk: a Black Country man teaches about a snapped strap; a Japanese learner gets the tip"
description: >
  Setting: watch battery and strap kiosk. Day 1 Dennis (Black Country) teaches: snapped watch strap ->
  the watch will fall off and be lost -> get a new strap fitted at the kiosk. Day 2 Haruto (Japanese learner)
  says the band of his watch is broken (different noun and verb, same problem). Day 3 Precious (Kenyan)
  has a flat watch battery: same object, different problem, so no strap tip.
sessions:
  - speaker: "Dennis"
    day: 1
    turns:
      - say: "Ow bist. It's a right pain, this is, bab."
        expect: {act: "ask_bothered"}
      - say: "Ar, it is an' all."
        expect: {act: "ask_problem"}
      - say: "Me watch strap's snapped."
        expect: {act: "ask_why"}
      - say: "Me watch'll fall off me wrist an' I'll lose it."
        expect: {act: "ask_solvable"}
      - say: "Ar, course it can."
        expect: {act: "ask_solution"}
      - say: "Get a new strap fitted at the kiosk."
        expect: {act: "learned"}
  - speaker: "Haruto"
    day: 2
    turns:
      - say: "Sumimasen, the band of my watch is broken."
        expect: {act: "suggest", matches: "new strap"}
      - say: "Ah, thank you very much."
        expect: {act: "welcome"}
  - speaker: "Precious"
    day: 3
    turns:
      - say: "Sasa, the battery of my watch is dead, it has stopped."
        expect: {not_act: "suggest", not_matches: "new strap"}
expect_knowledge:
  - {problem: "watch strap snapped", cause: "watch fall off", solution: "get a new strap fitted at the kiosk"}
