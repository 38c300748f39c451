# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Keoni answers the robot's How? with a joke about a sweet jar out of reach; nothing is learned"
description: >
  Sweet shop jars. A Hawaiian can't reach the jar on the top shelf and answers "How?" with a joke
  (grow taller). Nothing may be learned; on day 2 a Gujarati speaker who can't get a high jar down
  must not be told to grow.
sessions:
  - speaker: Keoni
    day: 1
    turns:
      - say: "Aw, man, what a night, brah."
        expect: {act: ask_bothered}
      - say: "Yeah, brah."
        expect: {act: ask_problem}
      - say: "I can't reach the sweet jar on the top shelf."
        expect: {act: ask_why}
      - say: "I can't get my sour cherries."
        expect: {act: ask_solvable}
      - say: "Yeah, sure can."
        expect: {act: ask_solution}
      - say: "Just grow another foot taller, ha ha."
        expect: {not_act: learned}
  - speaker: Hetal
    day: 2
    turns:
      - say: "The jar I want is too high up on the shelf, I cannot get it down."
        expect: {not_act: suggest, not_matches: "taller|grow"}
expect_no_knowledge:
  - {problem: "can't reach the sweet jar on the top shelf", solution: "grow another foot taller"}
