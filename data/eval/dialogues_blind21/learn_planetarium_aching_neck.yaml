# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Wilf teaches about neck aching from looking up at the planetarium dome show, Svetlana benefits"
description: "Setting: planetarium dome show. Teacher Wilf (Cumbrian) on day 1; Svetlana (Russian learner of English) states the same problem in other words on day 2; Dave (shift worker on a break) on day 3 is a near miss: same trouble, already over."
sessions:
  - speaker: "Wilf"
    turns:
      - say: "Ee, I'm not happy, me."
        expect: {act: ask_bothered}
      - say: "Aye."
        expect: {act: ask_problem}
      - say: "Me neck's aching from looking up at the dome."
        expect: {act: ask_why}
      - say: "I'll not be able to enjoy the rest of the show."
        expect: {act: ask_solvable}
      - say: "Aye, I reckon."
        expect: {act: ask_solution}
      - say: "Ask for one of the reclining seats at the back."
        expect: {act: learned}
  - speaker: "Svetlana"
    day: 2
    turns:
      - say: "My neck is very painful from watching the stars on the ceiling."
        expect: {act: suggest, matches: "reclin"}
      - say: "Spasibo, thank you."
        expect: {act: welcome}
  - speaker: "Dave"
    day: 3
    turns:
      - say: "Me neck was aching in the show but it's eased off now."
        expect: {not_act: suggest, not_matches: "reclin"}
expect_knowledge:
  - {problem: "neck aching from looking up", cause: "not enjoy the rest of the show", solution: "ask for a reclining seat"}
