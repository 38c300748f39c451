name: Pouring rain on the way to the car; borrow an umbrella
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Kev
  day: 1
  turns:
  - say: ugh this is so annoying
    expect:
      act: ask_bothered
  - say: yeah
    expect:
      act: ask_problem
  - say: it's chucking it down outside
    expect:
      act: ask_why
  - say: I'll get drenched walking to the car
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: by borrowing an umbrella from customer services
    expect:
      act: learned
- speaker: Hamza
  day: 2
  turns:
  - say: it's pouring with rain out there
    expect:
      act: suggest
      matches: umbrella
  - say: ta very much
    expect:
      act: welcome
- speaker: Sunita
  day: 3
  turns:
  - say: it's not raining at all now, lovely and sunny
    expect:
      not_act: suggest
