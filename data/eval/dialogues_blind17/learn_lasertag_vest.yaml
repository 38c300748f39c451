# Blind dialogue suite, set 17 (written 2026-12-24 from the background and the suite format only).
name: 'Laser tag arena: Hamish teaches swapping a dead vest, Chloe benefits, Dev''s jammed gun gets nothing'
description: 'Teacher is Scottish; the learner is a child. Near miss: the gun fails, not the vest.'
sessions:
- speaker: Hamish
  day: 1
  turns:
  - say: Och, this is pure rubbish.
    expect:
      act: ask_bothered
  - say: Yes.
    expect:
      act: ask_problem
  - say: My vest is not registering hits.
    expect:
      act: ask_why
  - say: We will lose the game.
    expect:
      act: ask_solvable
  - say: Yes.
    expect:
      act: ask_solution
  - say: By swapping it at the front desk.
    expect:
      act: learned
- speaker: Chloe
  day: 2
  turns:
  - say: My vest isnt counting when I get shot!
    expect:
      act: suggest
      matches: swap
  - say: Thank you!
    expect:
      act: welcome
- speaker: Dev
  day: 3
  turns:
  - say: My laser gun won't fire at all.
    expect:
      not_act: suggest
      not_matches: swap
expect_knowledge:
- problem: vest not registering hits
  cause: lose the game
  solution: swap it at the front desk
