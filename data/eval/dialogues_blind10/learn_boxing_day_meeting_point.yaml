name: Denise teaches a meeting point for the Boxing Day crush; Gary gets it, Shaz (crowd gone) does not
description: >
  Written blind (see README.md). Day 1 Denise teaches: packed in here -> I'll lose my kids
  in the crowd -> agree a meeting point. Day 2 Gary, a Northern speaker, says the same
  trouble in other words and must be told about a meeting point. Day 3 Shaz says the crowd
  has already gone, so no suggestion.
sessions:
  - speaker: Denise
    turns:
      - say: "Honestly, this is unbearable."
        expect: {act: ask_bothered}
      - say: "Yes, it is."
        expect: {act: ask_problem}
      - say: "It's absolutely packed in here."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll lose my kids in the crowd."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By agreeing a meeting point with them."
        expect: {act: learned}
  - speaker: Gary
    day: 2
    turns:
      - say: "Eh up, there's that many folk in here you can't move for bodies."
        expect: {act: suggest, matches: "meeting point"}
      - say: "Thanks, good idea that."
        expect: {act: welcome}
  - speaker: Shaz
    day: 3
    turns:
      - say: "It was heaving in here earlier but it's all calmed down now, lovely and quiet."
        expect: {not_act: suggest}
