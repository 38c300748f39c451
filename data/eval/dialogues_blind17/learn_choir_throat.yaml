# Blind dialogue suite, set 17 (written 2026-12-24 from the background and the suite format only).
name: 'Children''s choir rehearsal: Mrs Achterberg teaches honey and warm water, Lily benefits, Noah''s past sore throat gets nothing'
description: 'Teacher is a learner of English (Dutch); the learner is a child chorister. Near miss: the same trouble, already over.'
sessions:
- speaker: Mrs Achterberg
  day: 1
  turns:
  - say: Pff, this is so annoying for me.
    expect:
      act: ask_bothered
  - say: Yes.
    expect:
      act: ask_problem
  - say: My throat is sore.
    expect:
      act: ask_why
  - say: I can't sing the high notes.
    expect:
      act: ask_solvable
  - say: Yes.
    expect:
      act: ask_solution
  - say: By drinking honey and warm water.
    expect:
      act: learned
- speaker: Lily
  day: 2
  turns:
  - say: My throat's all scratchy and sore.
    expect:
      act: suggest
      matches: honey
  - say: Thank you very much.
    expect:
      act: welcome
- speaker: Noah
  day: 3
  turns:
  - say: My throat was sore last week but it's better now.
    expect:
      not_act: suggest
      not_matches: honey
expect_knowledge:
- problem: throat is sore
  cause: can't sing the high notes
  solution: drink honey and warm water
