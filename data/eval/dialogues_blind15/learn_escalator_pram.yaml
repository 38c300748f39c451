name: "Leanne teaches about a broken escalator with a pram, Thandi benefits, Marcus's broken pram wheel is different"
description: "Lift and escalator breakdown. Paraphrase in South African English; near miss shares the pram but is a different problem. Written blind, 2026-12-24."
sessions:
  - speaker: "Leanne"
    day: 1
    turns:
      - say: "Oh, you're joking."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The escalator is broken and I've got the pram."
        expect: {act: ask_why}
      - say: "I can't get up to the top floor."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By using the goods lift behind the toilets."
        expect: {act: learned}
  - speaker: "Thandi"
    day: 2
    turns:
      - say: "Eish, the escalator's packed up and I've got the baby in the pram."
        expect: {act: suggest, matches: "goods lift"}
      - say: "Shot, thanks!"
        expect: {act: welcome}
  - speaker: "Marcus"
    day: 3
    turns:
      - say: "The wheel's come off my pram."
        expect: {not_act: suggest, not_matches: "goods lift"}
expect_knowledge:
  - {solution: "use the goods lift behind the toilets"}
