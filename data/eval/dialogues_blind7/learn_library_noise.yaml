name: Too noisy to read in the library; go to the quiet room
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Bev
  day: 1
  turns:
  - say: it's way too noisy to read in here
    expect:
      act: ask_why
  - say: because I can't concentrate on my revision
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: go to the quiet room upstairs
    expect:
      act: learned
- speaker: Ellie
  day: 2
  turns:
  - say: so loud in the library i cant focus on anything
    expect:
      act: suggest
      matches: quiet
  - say: thank you
    expect:
      act: welcome
- speaker: Ryan
  day: 3
  turns:
  - say: the library is closed
    expect:
      not_act: suggest
