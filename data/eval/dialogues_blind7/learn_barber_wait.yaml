name: Two-hour wait at the barber; book online
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Jo
  day: 1
  turns:
  - say: the barber has a two hour wait
    expect:
      act: ask_why
  - say: I'll be late for my shift
    expect:
      act: ask_solvable
  - say: yeah
    expect:
      act: ask_solution
  - say: book online for tomorrow morning
    expect:
      act: learned
- speaker: Zara
  day: 2
  turns:
  - say: the barbers is rammed, there's a massive wait
    expect:
      act: suggest
      matches: book
  - say: thanks love
    expect:
      act: welcome
- speaker: Frank
  day: 3
  turns:
  - say: my haircut came out too short
    expect:
      not_act: suggest
