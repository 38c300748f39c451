name: "blind12: escalators out at the January clearance, the service lift"
description: "Written blind on 2026-12-24. Bronwen teaches that broken escalators stop a pushchair going upstairs and that the service lift solves it; Mohammed says it differently and gets the lift; Gail's escalator trouble is already over."
sessions:
  - speaker: "Bronwen"
    day: 1
    turns:
      - say: "Ugh, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The escalators are broken."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't get the pushchair upstairs."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By taking the service lift next to the toilets."
        expect: {act: learned}
  - speaker: "Mohammed"
    day: 2
    turns:
      - say: "Oh no, none of the escalators are going and I've got the buggy with me."
        expect: {act: suggest, matches: "lift"}
  - speaker: "Gail"
    day: 3
    turns:
      - say: "The escalator was out earlier, but it's running again now."
        expect: {not_act: suggest}
