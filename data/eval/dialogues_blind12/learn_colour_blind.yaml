name: "blind12: a colour-blind man choosing shirts, ask the staff"
description: "Written blind on 2026-12-24. Martin teaches that not telling the colours apart means buying the wrong colour and that asking a member of staff to read the label solves it; Des is colour-blind and the jumpers all look one shade; Rosa's shirt colour has run in the wash, a different problem."
sessions:
  - speaker: "Martin"
    day: 1
    turns:
      - say: "What a nightmare."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I can't tell the colours apart on these shirts."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll end up buying the wrong colour."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking a member of staff to read the colour off the label."
        expect: {act: learned}
  - speaker: "Des"
    day: 2
    turns:
      - say: "I'm colour-blind and these jumpers all look the same shade to me."
        expect: {act: suggest, matches: "staff"}
  - speaker: "Rosa"
    day: 3
    turns:
      - say: "The colour has run all over my new shirt in the wash."
        expect: {not_act: suggest}
