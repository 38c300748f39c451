name: "blind12: a whistling hearing aid outside the hearing-test booth, reseat the earpiece"
description: "Written blind on 2026-12-24. Maureen teaches that a whistling hearing aid stops her hearing people and that pushing the earpiece back in firmly fixes it; Cyril hears a squeal from his hearing aid; Agnieszka's hearing-aid battery has died, a different problem."
sessions:
  - speaker: "Maureen"
    day: 1
    turns:
      - say: "This is doing my head in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My hearing aid keeps whistling."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I can't hear what people are saying."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "By taking it out and pushing the earpiece back in firmly."
        expect: {act: learned}
  - speaker: "Cyril"
    day: 2
    turns:
      - say: "There's a horrible high squeal coming out of my hearing aid."
        expect: {act: suggest, matches: "earpiece"}
  - speaker: "Agnieszka"
    day: 3
    turns:
      - say: "The battery in my hearing aid has died."
        expect: {not_act: suggest}
