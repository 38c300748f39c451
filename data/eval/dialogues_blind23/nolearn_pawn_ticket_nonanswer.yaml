# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Dmytro gives a non-answer about a lost pawn ticket; nothing is learned"
description: >
  Pawnbroker. Dmytro, a Ukrainian learner of English, says he lost his pawn ticket and cannot get his
  guitar back before Christmas, then answers "how?" with a shrug of a non-answer. Nothing may be learned,
  and on day 2 Kev (Bristolian), who has lost his ticket too, must get no suggestion.
sessions:
  - speaker: "Dmytro"
    day: 1
    turns:
      - say: "Is not good, not good at all."
        expect: {act: "ask_bothered"}
      - say: "Yes."
        expect: {act: "ask_problem"}
      - say: "I lost my pawn ticket."
        expect: {act: "ask_why"}
      - say: "I cannot get my guitar back before Christmas."
        expect: {act: "ask_solvable"}
      - say: "Yes, I hope."
        expect: {act: "ask_solution"}
      - say: "I don't know... maybe, maybe not, who knows."
        expect: {not_act: "learned"}
  - speaker: "Kev"
    day: 2
    turns:
      - say: "I've gone and lost me ticket for the pawn shop."
        expect: {not_act: "suggest", not_matches: "who knows|maybe not"}
expect_no_knowledge:
  - {problem: "lost pawn ticket", solution: "maybe not who knows"}
