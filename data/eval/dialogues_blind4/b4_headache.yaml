name: Paul's splitting headache, Grace's pounding head
sessions:
  - speaker: Paul
    turns:
      - say: "I've got a splitting headache."
        expect: {act: ask_why}
      - say: "can't concentrate on anything and I've still got to find a present for the wife"
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: "Take some paracetamol."
        expect: {act: learned}
  - speaker: Grace
    day: 2
    turns:
      - say: "My head is absolutely pounding."
        expect: {act: suggest, matches: "paracetamol"}
expect_knowledge:
  - {solution: "take some paracetamol"}
