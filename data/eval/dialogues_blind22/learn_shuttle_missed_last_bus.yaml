# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Derek (blind man with a guide dog) teaches the free taxi phone after the last shuttle; Tomasz benefits"
description: "Setting: mall shuttle bus to the park-and-ride. Day 1 Derek (blind man with a guide dog) teaches the problem, its cause and a solution; day 2 Tomasz (Polish) says the same problem in other words and must be offered the solution; day 3 Dawn (Brummie) says something alike (same trouble averted) and must not be offered it."
sessions:
  - speaker: "Derek"
    day: 1
    turns:
      - say: "Well, that's just marvellous, isn't it."
        expect: {act: ask_bothered}
      - say: "Yes, I'm afraid so."
        expect: {act: ask_problem}
      - say: "I've missed the last shuttle bus to the park-and-ride."
        expect: {act: ask_why}
      - say: "My car's out there and I'll be stranded here with the dog."
        expect: {act: ask_solvable}
      - say: "I should think so, yes."
        expect: {act: ask_solution}
      - say: "Ring for a taxi on the free phone by the main doors."
        expect: {act: learned}
  - speaker: "Tomasz"
    day: 2
    turns:
      - say: "The last bus to the park and ride is gone already, I came too late."
        expect: {act: suggest, matches: "taxi"}
      - say: "Dziekuje, thank you."
        expect: {act: welcome}
  - speaker: "Dawn"
    day: 3
    turns:
      - say: "I thought I'd missed the last shuttle, bab, but there's one more at seven, phew."
        expect: {not_act: suggest, not_matches: "taxi"}
expect_knowledge:
  - {problem: "missed the last shuttle bus", cause: "stranded here", solution: "ring for a taxi on the free phone"}
