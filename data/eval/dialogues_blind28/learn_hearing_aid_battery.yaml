# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Hearing test booth: a Kenyan visitor teaches about a flat hearing-aid battery; a Welsh grandmother benefits"
description: >
  Setting: hearing test booth. Day 1 Wanjiru (Kenyan) teaches: the battery of her hearing aid is flat -> she
  cannot hear what people say -> buy the small hearing-aid batteries at the chemist downstairs. Day 2 Nerys
  (Welsh valleys grandmother) says her hearing aid has gone dead, the battery has run out. Day 3 Sam (nurse)
  has a flat phone battery: near miss.
sessions:
  - speaker: "Wanjiru"
    day: 1
    turns:
      - say: "Aki, this thing is so annoying."
        expect: {act: "ask_bothered"}
      - say: "Eeh, yes, it is."
        expect: {act: "ask_problem"}
      - say: "The battery of my hearing aid is flat."
        expect: {act: "ask_why"}
      - say: "I cannot hear what people are saying to me."
        expect: {act: "ask_solvable"}
      - say: "Yes, it can."
        expect: {act: "ask_solution"}
      - say: "Buy the small hearing aid batteries at the chemist downstairs."
        expect: {act: "learned"}
  - speaker: "Nerys"
    day: 2
    turns:
      - say: "Duw, my hearing aid's gone dead on me, love, the battery's run out."
        expect: {act: "suggest", matches: "chemist"}
      - say: "Oh diolch, you're a treasure."
        expect: {act: "welcome"}
  - speaker: "Sam"
    day: 3
    turns:
      - say: "My phone battery's flat and I need to ring the ward."
        expect: {not_act: "suggest", not_matches: "chemist"}
expect_knowledge:
  - {problem: "hearing aid battery flat", cause: "cannot hear people", solution: "buy the batteries at the chemist"}
