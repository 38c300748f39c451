name: "Wayne answers with a joke about the taxi queue; nothing is learned and Fiona gets no suggestion"
description: >
  Blind suite (written 24 December 2026). Taxi rank on Christmas eve. The answer to "How?" is a
  joke ("hijack one of Santa's reindeer lol").
sessions:
  - speaker: Wayne
    day: 1
    turns:
      - say: "So annoying, this."
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "The taxi queue is enormous."
        expect: {act: ask_why}
      - say: "We'll miss the carol concert."
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By hijacking one of Santa's reindeer lol"
        expect: {not_act: learned}
  - speaker: Fiona
    day: 2
    turns:
      - say: "there's about fifty people waiting for a cab out there and hardly any cars"
        expect: {not_act: suggest, not_matches: "reindeer|hijack"}
expect_no_knowledge:
  - {solution: "hijack one of Santa's reindeer"}
