# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Minh teaches that sunbed burn wants aloe vera gel; Gaz benefits"
description: >
  Tanning salon. Day 1 Minh, a Vietnamese learner of English, teaches: his shoulders are burned from
  the sunbed; it hurts when he wears his clothes; put aloe vera gel on it.
  Day 2 Gaz, a man with a hangover, has gone lobster red on the sunbeds and must be told about aloe vera.
  Day 3 Kwame (Ghanaian) has burnt his tongue on a hot drink: burnt, but no aloe vera.
sessions:
  - speaker: "Minh"
    day: 1
    turns:
      - say: "Aah, is very bad, very bad."
        expect: {act: "ask_bothered"}
      - say: "Yes, it is."
        expect: {act: "ask_problem"}
      - say: "My shoulders are burned from the sunbed."
        expect: {act: "ask_why"}
      - say: "It hurts when I wear my clothes."
        expect: {act: "ask_solvable"}
      - say: "Yes, it is possible."
        expect: {act: "ask_solution"}
      - say: "Put aloe vera gel on it."
        expect: {act: "learned"}
  - speaker: "Gaz"
    day: 2
    turns:
      - say: "Mate, I've gone lobster red on me back off them tanning beds."
        expect: {act: "suggest", matches: "aloe"}
      - say: "Cheers pal, appreciate it."
        expect: {act: "welcome"}
  - speaker: "Kwame"
    day: 3
    turns:
      - say: "Please, I have burnt my tongue on the hot chocolate from next door."
        expect: {not_act: "suggest", not_matches: "aloe"}
expect_knowledge:
  - {problem: "shoulders burned from the sunbed", cause: "hurts when I wear my clothes", solution: "put aloe vera gel on it"}
