# Blind dialogue suite, set 17 (written 2026-12-24 from the background and the suite format only).
name: 'Christmas tree lot: Gareth teaches hand cream for sap, Maureen benefits, Leon''s cold hands get nothing'
description: 'Teacher is Welsh; the learner is an older Yorkshire speaker. Near miss: cold hands, not sticky ones.'
sessions:
- speaker: Gareth
  day: 1
  turns:
  - say: Duw, this is a nightmare, isn't it.
    expect:
      act: ask_bothered
  - say: Yes.
    expect:
      act: ask_problem
  - say: My hands are covered in sap.
    expect:
      act: ask_why
  - say: Everything I touch gets sticky.
    expect:
      act: ask_solvable
  - say: Yes.
    expect:
      act: ask_solution
  - say: By rubbing hand cream on them.
    expect:
      act: learned
- speaker: Maureen
  day: 2
  turns:
  - say: Ee, I've got tree sap all over me hands, it's horrible.
    expect:
      act: suggest
      matches: hand cream
  - say: Thank you, love.
    expect:
      act: welcome
- speaker: Leon
  day: 3
  turns:
  - say: My hands are frozen, I forgot my gloves.
    expect:
      not_act: suggest
      not_matches: hand cream
expect_knowledge:
- problem: hands covered in sap
  cause: everything I touch gets sticky
  solution: rub hand cream on them
