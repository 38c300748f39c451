name: Phone almost dead; charge it at the charging station
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Marcus
  day: 1
  turns:
  - say: my phone is almost dead
    expect:
      act: ask_why
  - say: I won't be able to call my wife to pick me up
    expect:
      act: ask_solvable
  - say: yeah
    expect:
      act: ask_solution
  - say: by charging it at the charging station by the food court
    expect:
      act: learned
- speaker: Fatima
  day: 2
  turns:
  - say: my battery is on 2 percent
    expect:
      act: suggest
      matches: charg
  - say: oh brilliant thanks
    expect:
      act: welcome
- speaker: Derek
  day: 3
  turns:
  - say: my phone screen is cracked
    expect:
      not_act: suggest
