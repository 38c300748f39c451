name: "blind12: a burst suitcase zip before a holiday, a luggage strap"
description: "Written blind on 2026-12-24. Priya teaches that a burst suitcase zip means her clothes fall out and a luggage strap solves it; Tomasz's case won't shut because the zip has split; Heather's suitcase has lost a wheel, a different problem."
sessions:
  - speaker: "Priya"
    day: 1
    turns:
      - say: "Oh, for goodness' sake, this is so frustrating."
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "The zip on my suitcase has burst."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "All my clothes will fall out at the airport."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By putting a luggage strap round it."
        expect: {act: learned}
  - speaker: "Tomasz"
    day: 2
    turns:
      - say: "My case won't shut, the zip's split wide open."
        expect: {act: suggest, matches: "strap"}
  - speaker: "Heather"
    day: 3
    turns:
      - say: "One of the wheels has snapped off my suitcase."
        expect: {not_act: suggest}
