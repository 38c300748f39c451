name: Legs ache after the gym; stretch
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Gareth
  day: 1
  turns:
  - say: my legs are aching after the gym
    expect:
      act: ask_why
  - say: I'll struggle to walk round the shops
    expect:
      act: ask_solvable
  - say: yep
    expect:
      act: ask_solution
  - say: by stretching properly before you leave
    expect:
      act: learned
- speaker: Mei
  day: 2
  turns:
  - say: my legs are killing me since my workout
    expect:
      act: suggest
      matches: stretch
  - say: ta very much
    expect:
      act: welcome
- speaker: Leo
  day: 3
  turns:
  - say: my legs ached last week but they're fine now
    expect:
      not_act: suggest
