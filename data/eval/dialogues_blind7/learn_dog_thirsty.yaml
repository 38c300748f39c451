name: Thirsty dog; ask the pet shop for a water bowl
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Aisha
  day: 1
  turns:
  - say: the dog is really thirsty
    expect:
      act: ask_why
  - say: he'll get poorly in this heat
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: ask the pet shop for a water bowl, they keep one by the door
    expect:
      act: learned
- speaker: Sam
  day: 2
  turns:
  - say: my dog's desperate for a drink
    expect:
      act: suggest
      matches: bowl
  - say: cheers
    expect:
      act: welcome
- speaker: Gwen
  day: 3
  turns:
  - say: the dog is hungry
    expect:
      not_act: suggest
