name: Compost bags too heavy; use a trolley
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Lily
  day: 1
  turns:
  - say: these compost bags are too heavy to carry
    expect:
      act: ask_why
  - say: I'll hurt my back
    expect:
      act: ask_solvable
  - say: yeah
    expect:
      act: ask_solution
  - say: use one of the trolleys by the entrance
    expect:
      act: learned
- speaker: Ruth
  day: 2
  turns:
  - say: i can't lift this compost, it weighs a ton
    expect:
      act: suggest
      matches: trolley
  - say: thanks!
    expect:
      act: welcome
- speaker: Pete
  day: 3
  turns:
  - say: the compost is too expensive
    expect:
      not_act: suggest
