name: A headache, said plainly and then as "my head is killing me"
sessions:
  - speaker: Ian
    turns:
      - say: I've got a splitting headache.
        expect: {act: ask_why}
      - say: I can't concentrate on anything.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: Take a paracetamol, the pharmacy sells them.
        expect: {act: learned}
  - speaker: Nadia
    day: 2
    turns:
      - say: My head is killing me.
        expect: {act: suggest, matches: "paracetamol"}
      - say: Thank you so much
        expect: {act: welcome}
