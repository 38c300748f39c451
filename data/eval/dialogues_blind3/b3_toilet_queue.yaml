name: Sue and her nan face a massive toilet queue; Liz finds a long queue for the loos
sessions:
  - speaker: Sue
    turns:
      - say: The queue for the toilets is massive.
        expect: {act: ask_why}
      - say: My nan can't wait that long.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: Use the accessible toilet on the second floor.
        expect: {act: learned}
  - speaker: Liz
    day: 2
    turns:
      - say: There's a really long queue for the loos.
        expect: {act: suggest, matches: "accessible"}
