name: '"We" meets "I" (we can''t find the car park)'
knowledge:
  - {problem: I can't find the car park, cause: I will be late, solution: follow the blue signs, taught_by: Xena}
sessions:
  - speaker: Yuri
    turns:
      - say: We can't find the car park.
        expect: {act: suggest, solution: follow the blue signs}
