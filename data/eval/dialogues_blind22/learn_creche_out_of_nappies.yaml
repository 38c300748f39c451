# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Sophie (mum with a newborn) teaches asking the creche for a spare nappy; Fernanda benefits"
description: "Setting: mall creche. Day 1 Sophie (mum with a newborn) teaches the problem, its cause and a solution; day 2 Fernanda (Brazilian Portuguese) says the same problem in other words and must be offered the solution; day 3 Chloe (bride-to-be) says something alike (same trouble already over) and must not be offered it."
sessions:
  - speaker: "Sophie"
    day: 1
    turns:
      - say: "Oh god, today of all days."
        expect: {act: ask_bothered}
      - say: "Yes, honestly, yes."
        expect: {act: ask_problem}
      - say: "I've run out of nappies."
        expect: {act: ask_why}
      - say: "She'll get nappy rash if she stays in a wet one."
        expect: {act: ask_solvable}
      - say: "I hope so, yes."
        expect: {act: ask_solution}
      - say: "The creche will give you a spare nappy if you ask at the front desk."
        expect: {act: learned}
  - speaker: "Fernanda"
    day: 2
    turns:
      - say: "Desculpa, I have no more diapers for my baby, all finished."
        expect: {act: suggest, matches: "spare nappy|front desk"}
      - say: "Obrigada, thank you so much!"
        expect: {act: welcome}
  - speaker: "Chloe"
    day: 3
    turns:
      - say: "My sister ran out of nappies earlier but my mum brought a pack, so we're sorted now."
        expect: {not_act: suggest, not_matches: "spare nappy|front desk"}
expect_knowledge:
  - {problem: "run out of nappies", cause: "get nappy rash", solution: "ask at the front desk for a spare nappy"}
