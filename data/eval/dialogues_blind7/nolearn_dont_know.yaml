name: Teacher does not know a solution (bowling lane jams)
description: Blind7 no-learning suite (written blind, 23 December 2026). The teacher's answer goes wrong, nothing may be learned, and a later person with the same problem must not get a suggestion.
sessions:
- speaker: Wayne
  day: 1
  turns:
  - say: the bowling lane keeps jamming
    expect:
      act: ask_why
  - say: cos we keep losing our turn and the kids get upset
    expect:
      act: ask_solvable
  - say: yeah
    expect:
      act: ask_solution
  - say: no idea to be honest
    expect:
      not_act: learned
- speaker: Nina
  day: 2
  turns:
  - say: our lane's jammed again at the bowling
    expect:
      not_act: suggest
expect_no_knowledge:
- solution: no idea
