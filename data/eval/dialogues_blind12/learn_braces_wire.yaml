name: "blind12: a teenager's brace wire poking his cheek, orthodontic wax"
description: "Written blind on 2026-12-24. Kai teaches that a poking brace wire cuts his mouth and that wax over the end solves it; Amara has a sharp bit of brace stabbing the inside of her mouth; Ellis has aching teeth after a tightening, a different problem."
sessions:
  - speaker: "Kai"
    day: 1
    turns:
      - say: "Argh, I hate this."
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "The wire on my braces is poking into my cheek."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "My mouth is getting all cut up."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By pressing a bit of orthodontic wax over the end."
        expect: {act: learned}
  - speaker: "Amara"
    day: 2
    turns:
      - say: "There's a sharp bit sticking out of my brace and it's stabbing the inside of my mouth."
        expect: {act: suggest, matches: "wax"}
  - speaker: "Ellis"
    day: 3
    turns:
      - say: "My teeth ache since they tightened my braces this morning."
        expect: {not_act: suggest}
