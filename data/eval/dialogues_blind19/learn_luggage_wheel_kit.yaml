# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Luggage shop: broken suitcase wheel, buy a spare wheel kit"
description: "Linh (Vietnamese speaker) teaches that a broken suitcase wheel means she cannot pull it to the airport, and the luggage shop sells spare wheel kits; Dave (Bristol) has a case with a broken wheel; Ama's suitcase is too heavy for the plane."
sessions:
  - speaker: Linh
    day: 1
    turns:
      - say: "Oh no, very bad, very bad."
        expect: {act: ask_bothered}
      - say: "Yes, true."
        expect: {act: ask_problem}
      - say: "My suitcase wheel is broken."
        expect: {act: ask_why}
      - say: "I cannot pull it to the airport."
        expect: {act: ask_solvable}
      - say: "Yes, can."
        expect: {act: ask_solution}
      - say: "Buy a spare wheel kit at the luggage shop."
        expect: {act: learned}
  - speaker: Dave
    day: 2
    turns:
      - say: "My case has got a broken wheel, my lover."
        expect: {act: suggest, matches: "wheel kit"}
      - say: "Cheers, lover."
        expect: {act: welcome}
  - speaker: Ama
    day: 3
    turns:
      - say: "My suitcase is too heavy for the plane."
        expect: {not_act: suggest, not_matches: "wheel kit"}
expect_knowledge:
  - {problem: "suitcase wheel is broken", cause: "cannot pull it to the airport", solution: "buy a spare wheel kit at the luggage shop"}
