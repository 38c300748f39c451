name: Teacher answers with an unrelated remark (hot soft play)
description: Blind7 no-learning suite (written blind, 23 December 2026). The teacher's answer goes wrong, nothing may be learned, and a later person with the same problem must not get a suggestion.
sessions:
- speaker: Barry
  day: 1
  turns:
  - say: the soft play is way too hot
    expect:
      act: ask_why
  - say: the kids get cranky and start fighting
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: did you see the football last night?
    expect:
      not_act: learned
- speaker: Becky
  day: 2
  turns:
  - say: it's boiling in the soft play
    expect:
      not_act: suggest
      not_matches: football
expect_no_knowledge:
- solution: see the football
