# Blind dialogue suite, set 17 (written 2026-12-24 from the background and the suite format only).
name: 'Sleep demo: Dwayne teaches a lower pillow for a stiff neck, Karen benefits, Mrs Okafor''s stiff back gets nothing'
description: 'Teacher is Caribbean; the learner is American. Near miss: a stiff back, not a stiff neck.'
sessions:
- speaker: Dwayne
  day: 1
  turns:
  - say: Bwoy, dis ting a vex me.
    expect:
      act: ask_bothered
  - say: Yes.
    expect:
      act: ask_problem
  - say: My neck is stiff.
    expect:
      act: ask_why
  - say: I can't turn my head.
    expect:
      act: ask_solvable
  - say: Yes.
    expect:
      act: ask_solution
  - say: By using a lower pillow.
    expect:
      act: learned
- speaker: Karen
  day: 2
  turns:
  - say: I've got a real crick in my neck, like, I can barely look sideways.
    expect:
      act: suggest
      matches: pillow
  - say: Thanks so much!
    expect:
      act: welcome
- speaker: Mrs Okafor
  day: 3
  turns:
  - say: My lower back is stiff from standing all day.
    expect:
      not_act: suggest
      not_matches: pillow
expect_knowledge:
- problem: neck is stiff
  cause: can't turn my head
  solution: use a lower pillow
