name: Long pharmacy queue; use the collection machine
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Siobhan
  day: 1
  turns:
  - say: the pharmacy queue is really long
    expect:
      act: ask_why
  - say: because I'll miss my bus home
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: use the prescription collection machine by the door
    expect:
      act: learned
- speaker: Bill
  day: 2
  turns:
  - say: the line at the chemist is massive
    expect:
      act: suggest
      matches: machine
  - say: thanks!
    expect:
      act: welcome
- speaker: Tasha
  day: 3
  turns:
  - say: the pharmacy queue was long yesterday but there's nobody there today
    expect:
      not_act: suggest
