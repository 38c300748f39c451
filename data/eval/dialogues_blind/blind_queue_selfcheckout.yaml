name: Long queue at the tills, the second visitor says "line"; an unrelated problem gets no checkout advice
sessions:
  - speaker: Margaret
    turns:
      - say: The queue at the tills is massive.
        expect: {act: ask_why}
      - say: I'll miss my bus.
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: Use the self checkout.
        expect: {act: learned}
  - speaker: Carlos
    day: 2
    turns:
      - say: This line is so long, ugh.
        expect: {act: suggest, solution: use the self checkout, matches: "self.?check"}
      - say: Thank you!
        expect: {act: welcome}
  - speaker: Yuki
    day: 2
    turns:
      - say: I've got a blister on my heel.
        expect: {not_act: suggest, not_matches: "check ?out"}
expect_knowledge:
  - {cause: miss my bus, solution: use the self checkout}
