# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Shaz answers a question with a question about a carpet roll; nothing is learned"
description: >
  Carpet and flooring shop. Shaz (Bristolian) says the carpet roll won't fit in her car and she'll have
  to leave it till after Christmas, then answers "how?" with a question back. Nothing may be learned, and
  on day 2 Aroha (New Zealand) with a roll too long for her hatchback must get no suggestion.
sessions:
  - speaker: "Shaz"
    day: 1
    turns:
      - say: "Well that's just gert typical, innit."
        expect: {act: "ask_bothered"}
      - say: "Yeah, it is."
        expect: {act: "ask_problem"}
      - say: "The carpet roll won't fit in my car."
        expect: {act: "ask_why"}
      - say: "I'll have to leave it here till after Christmas."
        expect: {act: "ask_solvable"}
      - say: "Yeah, should be."
        expect: {act: "ask_solution"}
      - say: "Dunno, how would you do it then?"
        expect: {not_act: "learned"}
  - speaker: "Aroha"
    day: 2
    turns:
      - say: "This roll of carpet's way too long for the hatchback, eh."
        expect: {not_act: "suggest", not_matches: "how would you"}
expect_no_knowledge:
  - {problem: "carpet roll won't fit in car", solution: "how would you do it"}
