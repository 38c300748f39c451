name: A cracked phone screen, then a "smashed" one
sessions:
  - speaker: Zoe
    turns:
      - say: I dropped my phone and the screen cracked 😭
        expect: {act: ask_why}
      - say: I can't read my messages.
        expect: {act: ask_solvable}
      - say: "Yeah probably"
        expect: {act: ask_solution}
      - say: Get it repaired at the phone shop on level one.
        expect: {act: learned}
  - speaker: Lewis
    day: 2
    turns:
      - say: My phone screen is smashed.
        expect: {act: suggest, matches: "repair"}
      - say: Thanks
        expect: {act: welcome}
