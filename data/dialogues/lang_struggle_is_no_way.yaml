name: What one will struggle to do, said when asked if it can be solved, is no way to solve it
sessions:
  - speaker: Gareth
    turns:
      - say: my legs are aching after the gym
        expect: {act: ask_solvable}
      - say: I'll struggle to walk round the shops
        expect: {not_act: learned}
      - say: by stretching properly before you leave
        expect: {act: learned}
expect_knowledge:
  - {problem: my legs are aching, cause: the gym, relation: origin, solution: stretching}
expect_no_knowledge:
  - {solution: struggle to walk round the shops}
