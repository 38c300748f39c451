name: "blind16: Bethan teaches ironing through brown paper for candle wax on a jumper, Marcus benefits, Ama's burnt finger is different"
description: >
  Candle-making workshop. Day 1 Bethan has candle wax on her jumper, it will leave a stain, and
  ironing it through brown paper lifts it. Day 2 Marcus has hot wax down his sleeve. Day 3 Ama has
  burnt her finger on the wax, which brown paper does not fix.
sessions:
  - speaker: Bethan
    day: 1
    turns:
      - say: "Oh no, that's just typical."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I've got candle wax on my jumper."
        expect: {act: ask_why}
      - say: "It will leave a stain."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By ironing it through brown paper."
        expect: {act: learned}
  - speaker: Marcus
    day: 2
    turns:
      - say: "hot wax just dripped all down my jumper sleeve at the candle table"
        expect: {act: suggest, matches: "brown paper"}
      - say: "cheers, thanks"
        expect: {act: welcome}
  - speaker: Ama
    day: 3
    turns:
      - say: "I burnt my finger on the melted wax."
        expect: {not_act: suggest, not_matches: "brown paper"}
expect_knowledge:
  - {solution: "ironing it through brown paper"}
