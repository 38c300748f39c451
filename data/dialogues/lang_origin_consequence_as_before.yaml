name: A consequence ("I will get cold") is still learned and said as before, beside an origin
sessions:
  - speaker: Max
    turns:
      - say: It is freezing.
        expect: {act: ask_why, matches: "why freezing is a problem"}
      - say: I will get cold.
        expect: {act: ask_solvable, text: "Is it possible to solve this?"}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: By wearing a coat.
        expect: {act: learned}
  - speaker: Ann
    turns:
      - say: My back hurts.
        expect: {act: ask_why}
      - say: Because I'll be late for work.
        expect: {act: ask_solvable, text: "Is it possible to solve this?"}
      - say: Take a painkiller.
        expect: {act: learned}
  - speaker: Tina
    day: 2
    turns:
      - say: I am freezing.
        expect: {act: suggest, text: "In order to avoid getting cold, you should wear a coat."}
      - say: My back hurts.
        expect: {act: suggest, matches: "^In order to avoid being late", not_matches: "comes from"}
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat, relation: consequence}
  - {problem: my back hurts, solution: take a painkiller, relation: consequence}
expect_no_knowledge:
  - {relation: origin}
