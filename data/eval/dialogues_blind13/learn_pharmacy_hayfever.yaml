name: "Pharmacy counter: Mo teaches eye drops for hay fever, Bernie benefits, Lucy's sore eye is already better"
description: >
  Written blind (see README.md). Day 2 is a Glaswegian speaker; day 3 is a
  different eye trouble that is already over.
sessions:
  - speaker: Mo
    day: 1
    turns:
      - say: "Oh, this is unbearable."
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "My eyes are streaming with hay fever."
        expect: {act: ask_why}
      - say: "I can't see where I'm going."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By getting antihistamine eye drops from the pharmacy counter."
        expect: {act: learned}
  - speaker: Bernie
    day: 2
    turns:
      - say: "The pollen's got me, ma eyes are that itchy and watery I can hardly keep them open."
        expect: {act: suggest, matches: "drops"}
      - say: "Aw, thanks very much."
        expect: {act: welcome}
  - speaker: Lucy
    day: 3
    turns:
      - say: "I got sun cream in my eye this morning but it's fine now."
        expect: {not_act: suggest}
