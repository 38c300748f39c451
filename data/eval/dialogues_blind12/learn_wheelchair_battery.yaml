name: "blind12: a wheelchair battery running flat, charging at customer services"
description: "Written blind on 2026-12-24. Sandeep teaches that a nearly flat wheelchair battery strands him in the car park and that customer services will charge it; Lorraine's power chair is almost out of juice; Keith's wheelchair has a flat tyre, a different problem."
sessions:
  - speaker: "Sandeep"
    day: 1
    turns:
      - say: "Oh, that's just typical. This is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My wheelchair battery is nearly flat."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll be stranded in the car park."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking customer services to charge it."
        expect: {act: learned}
  - speaker: "Lorraine"
    day: 2
    turns:
      - say: "My power chair's almost out of juice."
        expect: {act: suggest, matches: "charg"}
  - speaker: "Keith"
    day: 3
    turns:
      - say: "My wheelchair's got a flat tyre."
        expect: {not_act: suggest}
