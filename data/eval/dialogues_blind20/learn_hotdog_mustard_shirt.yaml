# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Yorkshire dad teaches how to shift mustard off a shirt at the hot dog van
description: 'Setting: hot dog van in the car park. Teacher speaks Yorkshire; day 2 a Cockney says it differently; day 3 ''they''ve run out of mustard'' is a different problem with the same word.'
sessions:
- speaker: Trevor
  day: 1
  turns:
  - say: Oh for crying out loud.
    expect:
      act: ask_bothered
  - say: Aye, summat is, lad.
    expect:
      act: ask_problem
  - say: I've got mustard down me shirt.
    expect:
      act: ask_why
  - say: I'll look a right state at t'works do tonight.
    expect:
      act: ask_solvable
  - say: Aye, I reckon so.
    expect:
      act: ask_solution
  - say: Dab it with a bit of soda water, they've got bottles at the van.
    expect:
      act: learned
- speaker: Bianca
  day: 2
  turns:
  - say: Oi, I've only gone and splodged mustard all over me top.
    expect:
      act: suggest
      matches: soda water
  - say: Ta, you're a diamond.
    expect:
      act: welcome
- speaker: Gareth
  day: 3
  turns:
  - say: They've run out of mustard at the hot dog van, what kind of van is that.
    expect:
      not_act: suggest
      not_matches: soda water
expect_knowledge:
- problem: mustard down me shirt
  cause: look a state at the works do
  solution: dab it with soda water
