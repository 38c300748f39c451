# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Sal (New Yorker) teaches a vented windproof umbrella; Breesha (Manx) benefits"
description: >-
  Umbrella stall on a wet day. Day 2 in Manx English ("This brolly's after turning itself inside out"). Day 3 is the same trouble already over (fixed at the stall).
sessions:
  - speaker: "Sal"
    day: 1
    turns:
      - say: "You gotta be kidding me with this."
        expect: {act: "ask_bothered"}
      - say: "Yeah, you could say that."
        expect: {act: "ask_problem"}
      - say: "My umbrella keeps blowing inside out."
        expect: {act: "ask_why"}
      - say: "I'm gonna get soaked."
        expect: {act: "ask_solvable"}
      - say: "Sure."
        expect: {act: "ask_solution"}
      - say: "By getting a vented windproof umbrella."
        expect: {act: "learned"}
  - speaker: "Breesha"
    day: 2
    turns:
      - say: "This brolly's after turning itself inside out on me again in the wind."
        expect: {act: "suggest", matches: "windproof|vented"}
      - say: "Ah, thanks a million."
        expect: {act: "welcome"}
  - speaker: "Magnie"
    day: 3
    turns:
      - say: "Me umbrella blew inside oot earlier on, but da man at da stall fixed it, hit's fine noo."
        expect: {not_act: "suggest", not_matches: "windproof|vented"}
expect_knowledge:
  - {problem: "umbrella keeps blowing inside out", cause: "get soaked", solution: "get a vented windproof umbrella"}
