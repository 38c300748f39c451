name: Teacher answers with a joke (crowded food market)
description: Blind7 no-learning suite (written blind, 23 December 2026). The teacher's answer goes wrong, nothing may be learned, and a later person with the same problem must not get a suggestion.
sessions:
- speaker: Sharon
  day: 1
  turns:
  - say: the food market is too crowded
    expect:
      act: ask_why
  - say: I can't get to the taco stall
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: just fly over everyone lol 😂
    expect:
      not_act: learned
- speaker: Trevor
  day: 2
  turns:
  - say: it's absolutely rammed in the food market
    expect:
      not_act: suggest
      not_matches: fly
expect_no_knowledge:
- solution: fly over everyone
