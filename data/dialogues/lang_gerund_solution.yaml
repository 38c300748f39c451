name: A gerund solution is said back as a verb, not "get <gerund>"
sessions:
  - speaker: Ray
    turns:
      - say: My feet hurt.
        expect: {act: ask_why}
      - say: I can't walk any further.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Taking a break on a bench.
        expect: {act: learned}
  - speaker: Sue
    day: 2
    turns:
      - say: My feet hurt.
        expect: {act: suggest, not_matches: "get taking", matches: "you should take a break on a bench"}
