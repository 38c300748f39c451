name: Parcel locker code rejected; ask at the post office counter
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Dev
  day: 1
  turns:
  - say: ugh this is so annoying
    expect:
      act: ask_bothered
  - say: yeah
    expect:
      act: ask_problem
  - say: the parcel locker keeps saying my code is wrong
    expect:
      act: ask_why
  - say: cos I cant get my parcel out and I need it today
    expect:
      act: ask_solvable
  - say: yeah
    expect:
      act: ask_solution
  - say: just ask at the post office counter, they can open it for you
    expect:
      act: learned
- speaker: Chloe
  day: 2
  turns:
  - say: my code for the parcel lockers isnt working
    expect:
      act: suggest
      matches: counter
  - say: cheers
    expect:
      act: welcome
- speaker: Connor
  day: 3
  turns:
  - say: my parcel never turned up at all
    expect:
      not_act: suggest
