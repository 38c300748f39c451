# Blind dialogue suite, set 17 (written 2026-12-24 from the background and the suite format only).
name: 'Pancake stall: Amara teaches cold milk for a burnt tongue, Jordan benefits, Ellie''s healed tongue gets nothing'
description: 'Teacher is Nigerian; the learner texts without apostrophes. Near miss: the same trouble, already over.'
sessions:
- speaker: Amara
  day: 1
  turns:
  - say: Haba, this is so annoying o.
    expect:
      act: ask_bothered
  - say: Yes.
    expect:
      act: ask_problem
  - say: I have burnt my tongue.
    expect:
      act: ask_why
  - say: It stings.
    expect:
      act: ask_solvable
  - say: Yes.
    expect:
      act: ask_solution
  - say: By sipping cold milk.
    expect:
      act: learned
- speaker: Jordan
  day: 2
  turns:
  - say: ow ow just scalded my tongue on this crepe
    expect:
      act: suggest
      matches: milk
  - say: thanks!!
    expect:
      act: welcome
- speaker: Ellie
  day: 3
  turns:
  - say: I burnt my tongue here yesterday but it's completely fine now.
    expect:
      not_act: suggest
      not_matches: milk
expect_knowledge:
- problem: burnt my tongue
  cause: it stings
  solution: sip cold milk
