name: What one will struggle to do, said when asked if it can be solved, is what the trouble leads to, never a way to solve it
sessions:
  - speaker: Gareth
    turns:
      - say: my legs are aching
        expect: {act: ask_why}
      - say: I went to the gym this morning
        expect: {act: ask_solvable, matches: "^So it comes from"}
      # The why was answered with an origin: what the trouble leads to comes now.
      - say: I'll struggle to walk round the shops
        expect: {act: ask_solvable, not_act: learned, matches: "struggle to walk"}
      - say: "yes"
        expect: {act: ask_solution}
      - say: by stretching properly before you leave
        expect: {act: learned}
  - speaker: Mei
    day: 2
    turns:
      - say: my legs are aching after the gym
        expect: {act: suggest, matches: "avoid struggling.*stretch"}
expect_knowledge:
  - {problem: my legs are aching, cause: go to the gym, relation: origin}
  - {problem: my legs are aching, cause: struggle to walk round the shops, relation: consequence, solution: stretch properly before you leave}
expect_no_knowledge:
  - {solution: struggle to walk round the shops}
