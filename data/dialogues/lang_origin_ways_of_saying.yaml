name: Origins said as people say them (from..., the perfect, because + past) are learned as origins
sessions:
  - speaker: Ada
    turns:
      - say: My back hurts.
        expect: {act: ask_why}
      - say: From carrying all the shopping.
        expect: {act: ask_solvable, matches: "^So it comes from carrying all the shopping\\."}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: By using a trolley.
        expect: {act: learned}
  - speaker: Ben
    turns:
      - say: My feet hurt.
        expect: {act: ask_why}
      - say: I've been walking all day.
        expect: {act: ask_solvable, matches: "comes from walking"}
      - say: Sit down on a bench.
        expect: {act: learned}
  - speaker: Cleo
    turns:
      - say: I am so tired.
        expect: {act: ask_why}
      - say: Because I slept badly.
        expect: {act: ask_solvable, matches: "comes from sleeping"}
      - say: Have a coffee.
        expect: {act: learned}
  - speaker: Dan
    day: 2
    turns:
      - say: My feet hurt.
        expect: {act: suggest, text: "If it comes from walking, you should sit down on a bench.", not_matches: "in order to avoid"}
expect_knowledge:
  - {problem: my back hurts, cause: carry all the shopping, solution: use a trolley, relation: origin}
  - {problem: my feet hurt, cause: walk, solution: sit down on a bench, relation: origin}
  - {problem: tired, cause: sleep, solution: have a coffee, relation: origin}
expect_no_knowledge:
  - {relation: consequence}
