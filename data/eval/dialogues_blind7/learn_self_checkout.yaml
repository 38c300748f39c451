name: Self-checkout unexpected item; wave to the assistant
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Priya
  day: 1
  turns:
  - say: the self checkout keeps saying unexpected item in the bagging area
    expect:
      act: ask_why
  - say: well I can't finish paying for my shopping
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: just wave at the assistant and they'll clear it
    expect:
      act: learned
- speaker: Owen
  day: 2
  turns:
  - say: ugh this till keeps beeping about an unexpected item
    expect:
      act: suggest
      matches: assistant
  - say: thank you
    expect:
      act: welcome
- speaker: Maureen
  day: 3
  turns:
  - say: the self checkout won't take cash
    expect:
      not_act: suggest
