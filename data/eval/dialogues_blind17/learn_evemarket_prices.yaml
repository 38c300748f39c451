# Blind dialogue suite, set 17 (written 2026-12-24 from the background and the suite format only).
name: 'Evening market: Siobhan teaches using a phone torch, Bex benefits, Olu who lost his friend gets nothing'
description: 'Teacher is Irish; the learner is Geordie. Near miss: cannot see a person, not the prices.'
sessions:
- speaker: Siobhan
  day: 1
  turns:
  - say: Ah for feck's sake.
    expect:
      act: ask_bothered
  - say: Yes.
    expect:
      act: ask_problem
  - say: I can't see the prices on the stalls.
    expect:
      act: ask_why
  - say: I will pay too much.
    expect:
      act: ask_solvable
  - say: Yes.
    expect:
      act: ask_solution
  - say: By using the torch on my phone.
    expect:
      act: learned
- speaker: Bex
  day: 2
  turns:
  - say: Howay, it's that dark I cannit read the price tags on owt.
    expect:
      act: suggest
      matches: torch
  - say: Thanks pet.
    expect:
      act: welcome
- speaker: Olu
  day: 3
  turns:
  - say: I can't see my friend anywhere, we got separated in the crowd.
    expect:
      not_act: suggest
      not_matches: torch
expect_knowledge:
- problem: can't see the prices on the stalls
  cause: pay too much
  solution: use the torch on my phone
