name: A known trouble said beside a new one gets its solution ("my shoes have rubbed and I've got a blister")
sessions:
  - speaker: Sean
    turns:
      - say: These new boots have given me a blister
        expect: {act: ask_why}
      - say: it really hurts when I walk
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: put a plaster on it
        expect: {act: learned}
  - speaker: Ruth
    turns:
      - say: my shoes have rubbed and I've got a blister on my foot
        expect: {act: suggest, matches: plaster}
  - speaker: Dev
    turns:
      - say: I'm freezing and I'll get a blister from these boots
        expect: {not_act: suggest}
