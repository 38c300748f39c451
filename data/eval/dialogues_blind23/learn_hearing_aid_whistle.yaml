# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Walter teaches that a whistling hearing aid needs a fresh battery; Jory benefits"
description: >
  Hot tub showroom. Day 1 Walter, a grandfather with hearing aids, teaches: his hearing aid keeps
  whistling; he can't hear what the salesman is telling him; put a fresh battery in it.
  Day 2 Jory (Cornish) says his hearing aid is squealing and must be told about the battery.
  Day 3 Agnes has dropped her hearing aid down the side of a tub: a battery is no answer.
sessions:
  - speaker: "Walter"
    day: 1
    turns:
      - say: "Oh, dear me. What a palaver."
        expect: {act: "ask_bothered"}
      - say: "Well, yes."
        expect: {act: "ask_problem"}
      - say: "My hearing aid keeps whistling."
        expect: {act: "ask_why"}
      - say: "I can't hear what the salesman is telling me."
        expect: {act: "ask_solvable"}
      - say: "Oh yes."
        expect: {act: "ask_solution"}
      - say: "By putting a fresh battery in it."
        expect: {act: "learned"}
  - speaker: "Jory"
    day: 2
    turns:
      - say: "Me hearing aid's squealing summat awful, 'tis driving me mad."
        expect: {act: "suggest", matches: "batter"}
      - say: "Oh ta, thanks my 'ansum."
        expect: {act: "welcome"}
  - speaker: "Agnes"
    day: 3
    turns:
      - say: "My hearing aid's fallen down the side of that hot tub and I can't reach it."
        expect: {not_act: "suggest", not_matches: "batter"}
expect_knowledge:
  - {problem: "hearing aid whistling", cause: "can't hear", solution: "put a fresh battery in it"}
