# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Gary (Brummie) answers with a joke about a grandson who cannot see the trains; nothing is learned, Fernanda gets no suggestion"
description: "Setting: model railway display. Day 1 Gary (Brummie) gets as far as the question how to solve it, then answers with no solution (joke); the robot must not learn it. Day 2 Fernanda (Brazilian Portuguese) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Gary"
    day: 1
    turns:
      - say: "Tut, it's a right palaver this is."
        expect: {act: ask_bothered}
      - say: "Ar, it is."
        expect: {act: ask_problem}
      - say: "Me grandson can't see the trains over the crowd."
        expect: {act: ask_why}
      - say: "He'll get bored and start kicking off."
        expect: {act: ask_solvable}
      - say: "Ar, probably."
        expect: {act: ask_solution}
      - say: "Stick him on the roof of the train, bab, first class! Haha."
        expect: {not_act: learned}
  - speaker: "Fernanda"
    day: 2
    turns:
      - say: "My little boy he is too short, he cannot see the railway, all the big people in front."
        expect: {not_act: suggest, not_matches: "roof|first class"}
expect_no_knowledge:
  - {problem: "grandson can't see the trains", solution: "stick him on the roof of the train"}
