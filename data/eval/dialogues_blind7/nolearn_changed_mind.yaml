name: Teacher changes their mind (charity shop changing room)
description: Blind7 no-learning suite (written blind, 23 December 2026). The teacher's answer goes wrong, nothing may be learned, and a later person with the same problem must not get a suggestion.
sessions:
- speaker: Jade
  day: 1
  turns:
  - say: the changing room in the charity shop is locked
    expect:
      act: ask_why
  - say: I can't try this coat on
    expect:
      act: ask_solvable
  - say: yeah
    expect:
      act: ask_solution
  - say: actually forget it, doesn't matter
    expect:
      not_act: learned
- speaker: Imran
  day: 2
  turns:
  - say: the charity shop changing room won't open
    expect:
      not_act: suggest
expect_no_knowledge:
- solution: forget it
