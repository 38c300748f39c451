name: Teacher gives a phone number instead of a solution (no signal)
description: Blind7 no-learning suite (written blind, 23 December 2026). The teacher's answer goes wrong, nothing may be learned, and a later person with the same problem must not get a suggestion.
sessions:
- speaker: Kayla
  day: 1
  turns:
  - say: my phone's got no signal in here
    expect:
      act: ask_why
  - say: I can't message my kids
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: just text me on 07700 900123 and I'll tell you
    expect:
      not_act: learned
- speaker: Mo
  day: 2
  turns:
  - say: I've got no signal at all on my phone
    expect:
      not_act: suggest
      not_matches: 07700|900123
