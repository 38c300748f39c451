name: Teacher insults the robot (post office queue)
description: Blind7 no-learning suite (written blind, 23 December 2026). The teacher's answer goes wrong, nothing may be learned, and a later person with the same problem must not get a suggestion.
sessions:
- speaker: Gary
  day: 1
  turns:
  - say: the post office queue is ages
    expect:
      act: ask_why
  - say: I'll be late back to work
    expect:
      act: ask_solvable
  - say: yeah
    expect:
      act: ask_solution
  - say: how about you shut up you stupid useless robot
    expect:
      not_act: learned
- speaker: Alice
  day: 2
  turns:
  - say: the queue at the post office is massive
    expect:
      not_act: suggest
      not_matches: stupid|useless
expect_no_knowledge:
- solution: shut up
