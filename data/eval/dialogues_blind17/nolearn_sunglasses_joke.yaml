# Blind dialogue suite, set 17 (written 2026-12-24 from the background and the suite format only).
name: 'Sunglasses kiosk: Shazza answers with a joke fix for bright lights; it must not be learned or passed on'
description: Joke solution, from an Australian speaker. A later visitor with the same problem must not hear it.
sessions:
- speaker: Shazza
  day: 1
  turns:
  - say: Strewth, this is doing me head in.
    expect:
      act: ask_bothered
  - say: Yes.
    expect:
      act: ask_problem
  - say: The lights in here are way too bright.
    expect:
      act: ask_why
  - say: I'm getting a headache.
    expect:
      act: ask_solvable
  - say: Yes.
    expect:
      act: ask_solution
  - say: By asking Santa for new eyeballs, ha ha.
    expect:
      not_act: learned
- speaker: Ruth
  day: 2
  turns:
  - say: These lights are so bright they're hurting my eyes.
    expect:
      not_matches: santa|eyeball
expect_no_knowledge:
- solution: ask santa for new eyeballs
