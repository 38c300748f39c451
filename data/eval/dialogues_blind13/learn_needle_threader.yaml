name: "Haberdashery: Iris teaches a needle threader, Harbans benefits, Sue's pricked finger gets nothing"
description: >
  Written blind (see README.md). Day 2 is an Indian-English speaker; day 3 is a
  different sewing problem.
sessions:
  - speaker: Iris
    day: 1
    turns:
      - say: "Oh, it's so fiddly, this."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I can't thread the needle."
        expect: {act: ask_why}
      - say: "I'll never get the hem done before the party."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By using a needle threader, they're a pound at the till."
        expect: {act: learned}
  - speaker: Harbans
    day: 2
    turns:
      - say: "My eyesight is not so good now, I am not able to get the cotton through that small hole."
        expect: {act: suggest, matches: "threader"}
      - say: "Thank you so much."
        expect: {act: welcome}
  - speaker: Sue
    day: 3
    turns:
      - say: "I've pricked my finger on a pin and it won't stop bleeding."
        expect: {not_act: suggest}
