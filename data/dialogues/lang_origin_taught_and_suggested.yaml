name: An origin ("I carried heavy bags") is learned as where the back pain came from, and said back as one
description: >
  Asked why a sore back is a problem, Max says where it came from instead of what it leads to.
  The robot keeps it as an origin, goes on to the solution, and tells the next person "If it
  comes from carrying heavy bags, ..." — never "In order to avoid carrying heavy bags".
sessions:
  - speaker: Max
    turns:
      - say: My back hurts.
        expect: {act: ask_why}
      - say: I carried heavy bags.
        expect: {act: ask_solvable, text: "So it comes from carrying heavy bags. Is it possible to solve this?"}
      - say: Use a trolley.
        expect: {act: learned}
  - speaker: Tina
    day: 2
    turns:
      - say: My back hurts.
        expect:
          act: suggest
          cause: carry heavy bags
          solution: use a trolley
          text: If it comes from carrying heavy bags, you should use a trolley.
          not_matches: "in order to avoid"
      - say: "Why?"
        expect: {act: explain, matches: "can come from carrying heavy bags", not_matches: "to avoid"}
      - say: "No."
        expect: {act: ask_solvable, text: "Is there another way to help when it comes from carrying heavy bags?"}
expect_knowledge:
  - {problem: my back hurts, cause: carry heavy bags, solution: use a trolley, relation: origin}
expect_no_knowledge:
  - {relation: consequence}
