name: "Mobility-scooter hire: Maureen teaches the ramp for a high kerb, Stan benefits, Edna's flashing battery light gets nothing"
description: >
  Written blind (see README.md). Day 3 is a different scooter problem.
sessions:
  - speaker: Maureen
    day: 1
    turns:
      - say: "It's hopeless, this is."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My mobility scooter can't get up the kerb by the bus stop."
        expect: {act: ask_why}
      - say: "I'll miss my bus home."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By going along to the ramp next to the cash machines."
        expect: {act: learned}
  - speaker: Stan
    day: 2
    turns:
      - say: "This scooter won't go up onto the pavement, the edge is too high, and my bus is due any minute."
        expect: {act: suggest, matches: "ramp"}
      - say: "Thank you, son."
        expect: {act: welcome}
  - speaker: Edna
    day: 3
    turns:
      - say: "The battery light on my scooter is flashing red."
        expect: {not_act: suggest}
