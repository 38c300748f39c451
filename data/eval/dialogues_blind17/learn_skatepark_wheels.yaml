# Blind dialogue suite, set 17 (written 2026-12-24 from the background and the suite format only).
name: 'Indoor skate park: Kai teaches oiling seized wheels, Tyrone benefits, Mia''s cracked deck gets nothing'
description: 'Teacher is a teenager; the paraphrase uses ''locking up'' for ''seizing up''. Near miss: a different board problem.'
sessions:
- speaker: Kai
  day: 1
  turns:
  - say: Ugh, this is doing my head in.
    expect:
      act: ask_bothered
  - say: Yes.
    expect:
      act: ask_problem
  - say: My skateboard wheels keep seizing up.
    expect:
      act: ask_why
  - say: I'll fall off.
    expect:
      act: ask_solvable
  - say: Yes.
    expect:
      act: ask_solution
  - say: By putting a drop of oil on the bearings.
    expect:
      act: learned
- speaker: Tyrone
  day: 2
  turns:
  - say: Bruv the wheels on my board keep locking up
    expect:
      act: suggest
      matches: oil
  - say: Cheers, nice one.
    expect:
      act: welcome
- speaker: Mia
  day: 3
  turns:
  - say: My skateboard deck has cracked right down the middle.
    expect:
      not_act: suggest
      not_matches: oil
expect_knowledge:
- problem: skateboard wheels keep seizing up
  cause: fall off
  solution: put a drop of oil on the bearings
