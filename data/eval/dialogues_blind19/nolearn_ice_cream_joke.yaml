# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Ice-cream parlour: a joke instead of a solution is not learned"
description: "Tariq's ice cream is melting over his hand; asked how to solve it he jokes. Nothing may be learned and Lily (a child) gets no suggestion."
sessions:
  - speaker: Tariq
    day: 1
    turns:
      - say: "Oh, for crying out loud."
        expect: {act: ask_bothered}
      - say: "Yep."
        expect: {act: ask_problem}
      - say: "My ice cream is melting all over my hand."
        expect: {act: ask_why}
      - say: "It's dripping on my new coat."
        expect: {act: ask_solvable}
      - say: "Yeah, I reckon."
        expect: {act: ask_solution}
      - say: "Move to the North Pole, ha ha!"
        expect: {not_act: learned}
  - speaker: Lily
    day: 2
    turns:
      - say: "my ice cream is melting everywhere"
        expect: {not_act: suggest, not_matches: "north pole"}
expect_no_knowledge:
  - {problem: "ice cream is melting", solution: "move to the north pole"}
