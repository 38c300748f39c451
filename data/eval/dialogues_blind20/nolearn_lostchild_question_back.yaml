# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: A question back instead of a solution for a lost child must not be learned
description: 'Setting: lost child point. A Nigerian father answers the robot''s ''How?'' with a question back.'
sessions:
- speaker: Tunde
  day: 1
  turns:
  - say: Ah, this is not good at all.
    expect:
      act: ask_bothered
  - say: Yes, please.
    expect:
      act: ask_problem
  - say: I can't find my son.
    expect:
      act: ask_why
  - say: He is only five and he does not know this mall.
    expect:
      act: ask_solvable
  - say: Yes, it must be solved.
    expect:
      act: ask_solution
  - say: Why are you asking me? Don't you know?
    expect:
      not_act: learned
- speaker: Linda
  day: 2
  turns:
  - say: My little boy has wandered off and I can't see him anywhere.
    expect:
      not_act: suggest
      not_matches: why are you asking|don't you know
expect_no_knowledge:
- problem: can't find my son
  solution: why are you asking me
