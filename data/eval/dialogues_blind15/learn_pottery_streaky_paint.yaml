name: "Megan teaches about streaky paint on a mug, Lily (a child) benefits, Hassan's spilt paint is different"
description: "Pottery-painting cafe. Paraphrase by a child of about eight; near miss is spilt paint. Written blind, 2026-12-24."
sessions:
  - speaker: "Megan"
    day: 1
    turns:
      - say: "This is so frustrating."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My paint keeps going streaky on the mug."
        expect: {act: ask_why}
      - say: "It will look blotchy after it's fired."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By putting on three thin coats."
        expect: {act: learned}
  - speaker: "Lily"
    day: 2
    turns:
      - say: "my paint is all stripy on my plate and i want it smooth"
        expect: {act: suggest, matches: "thin coat"}
      - say: "thank you robot"
        expect: {act: welcome}
  - speaker: "Hassan"
    day: 3
    turns:
      - say: "I've spilt a whole pot of paint on my jeans."
        expect: {not_act: suggest, not_matches: "thin coat"}
expect_knowledge:
  - {solution: "put on three thin coats"}
