# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Priya teaches that the step at the maze exit is avoided by the side gate; Taras benefits"
description: >
  Christmas light maze. Day 1 Priya, a wheelchair user, teaches: there's a step at the maze exit and
  her wheelchair can't get over it; she'll be stuck inside the maze; use the side gate by the reindeer,
  it has a ramp. Day 2 Taras, a Ukrainian learner, says in his own words that he cannot get his chair up
  the kerb at the end of the maze, and must be told about the side gate. Day 3 Earl (American Southern)
  had the same step, but it is already behind him: no suggestion.
sessions:
  - speaker: "Priya"
    day: 1
    turns:
      - say: "Brilliant. Just brilliant."
        expect: {act: "ask_bothered"}
      - say: "Yeah, go on then."
        expect: {act: "ask_problem"}
      - say: "There's a step at the maze exit and my wheelchair can't get over it."
        expect: {act: "ask_why"}
      - say: "I'll be stuck inside the maze."
        expect: {act: "ask_solvable"}
      - say: "Yep, there's a way."
        expect: {act: "ask_solution"}
      - say: "Use the side gate by the reindeer, it's got a ramp."
        expect: {act: "learned"}
  - speaker: "Taras"
    day: 2
    turns:
      - say: "I am in wheelchair and at the end of the maze is a kerb, I cannot go up."
        expect: {act: "suggest", matches: "side gate|ramp"}
      - say: "Thank you, is very helpful."
        expect: {act: "welcome"}
  - speaker: "Earl"
    day: 3
    turns:
      - say: "There was a step at the end of the maze but my boy lifted the stroller over, we're all good now."
        expect: {not_act: "suggest", not_matches: "side gate|ramp"}
expect_knowledge:
  - {problem: "step at the maze exit", cause: "stuck inside the maze", solution: "use the side gate by the reindeer"}
