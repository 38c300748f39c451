# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Italian tourist teaches that the left luggage desk takes heavy suitcases
description: 'Setting: left luggage desk. Teacher is an Italian learner of English; day 2 a Scouser says his case weighs a ton; day 3 a case too small for the presents is a different problem.'
sessions:
- speaker: Giulia
  day: 1
  turns:
  - say: Mamma mia, what a disaster.
    expect:
      act: ask_bothered
  - say: Yes, yes, something is.
    expect:
      act: ask_problem
  - say: My suitcase is too heavy.
    expect:
      act: ask_why
  - say: I cannot carry it in all the shops, my arm is hurting.
    expect:
      act: ask_solvable
  - say: Yes, is possible.
    expect:
      act: ask_solution
  - say: Leave it at the left luggage desk near the main entrance.
    expect:
      act: learned
- speaker: Gaz
  day: 2
  turns:
  - say: Me case weighs an absolute ton, la.
    expect:
      act: suggest
      matches: left luggage
  - say: Sound, ta mate.
    expect:
      act: welcome
- speaker: Sunita
  day: 3
  turns:
  - say: My suitcase is too small for all the presents I have bought.
    expect:
      not_act: suggest
      not_matches: left luggage
expect_knowledge:
- problem: suitcase is too heavy
  cause: cannot carry it in the shops
  solution: leave it at the left luggage desk
