# Blind dialogue suite, set 17 (written 2026-12-24 from the background and the suite format only).
name: 'Watch repair kiosk: Mr Whitaker teaches a battery change, Terry benefits, Priya''s snapped strap gets nothing'
description: 'Teacher is an older formal speaker; the learner is Cockney. Near miss: a broken strap, not a stopped watch.'
sessions:
- speaker: Mr Whitaker
  day: 1
  turns:
  - say: Oh, how very tiresome.
    expect:
      act: ask_bothered
  - say: Yes.
    expect:
      act: ask_problem
  - say: My watch has stopped.
    expect:
      act: ask_why
  - say: I will miss my train.
    expect:
      act: ask_solvable
  - say: Yes.
    expect:
      act: ask_solution
  - say: By getting the battery changed at the kiosk.
    expect:
      act: learned
- speaker: Terry
  day: 2
  turns:
  - say: Me watch has died on me, the hands ain't moved since breakfast.
    expect:
      act: suggest
      matches: battery
  - say: Ta, mate.
    expect:
      act: welcome
- speaker: Priya
  day: 3
  turns:
  - say: The strap on my watch has snapped.
    expect:
      not_act: suggest
      not_matches: battery
expect_knowledge:
- problem: watch has stopped
  cause: miss my train
  solution: get the battery changed at the kiosk
