name: Lift out of order with a pushchair; use the ramp
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Tom
  day: 1
  turns:
  - say: ugh this is so annoying
    expect:
      act: ask_bothered
  - say: yeah
    expect:
      act: ask_problem
  - say: the lift is out of order
    expect:
      act: ask_why
  - say: I can't get the pushchair upstairs
    expect:
      act: ask_solvable
  - say: yeah
    expect:
      act: ask_solution
  - say: use the ramp by the car park entrance
    expect:
      act: learned
- speaker: Dot
  day: 2
  turns:
  - say: the elevator's broken and I've got the buggy
    expect:
      act: suggest
      matches: ramp
  - say: thx
    expect:
      act: welcome
- speaker: Phil
  day: 3
  turns:
  - say: the lift was broken earlier but it's working again now
    expect:
      not_act: suggest
