name: Freezing hands at the ice rink; wear gloves
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Nadia
  day: 1
  turns:
  - say: my hands are freezing from the ice rink
    expect:
      act: ask_why
  - say: cos I can't do up my skates
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: by wearing gloves
    expect:
      act: learned
- speaker: Ollie
  day: 2
  turns:
  - say: cant feel my fingers after all that skating
    expect:
      act: suggest
      matches: glove
  - say: thanks love
    expect:
      act: welcome
- speaker: Amara
  day: 3
  turns:
  - say: my feet hurt from these skates
    expect:
      not_act: suggest
