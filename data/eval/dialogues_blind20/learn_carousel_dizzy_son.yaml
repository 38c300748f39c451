# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Indian mother teaches what to do when a child is dizzy after the carousel
description: 'Setting: carousel. Teacher speaks Indian English about her son who is with her; day 2 a Filipino father says his boy''s head is spinning; day 3 ''dizzy with excitement'' is figurative.'
sessions:
- speaker: Anjali
  day: 1
  turns:
  - say: Arre, this is too much irritating.
    expect:
      act: ask_bothered
  - say: Yes, something is there.
    expect:
      act: ask_problem
  - say: My son is feeling dizzy after the carousel.
    expect:
      act: ask_why
  - say: He may vomit on his new clothes.
    expect:
      act: ask_solvable
  - say: Yes, definitely.
    expect:
      act: ask_solution
  - say: Make him sit on the bench and look at one fixed point for some minutes.
    expect:
      act: learned
- speaker: Jomar
  day: 2
  turns:
  - say: My little boy's head is spinning na after riding the horses, he can't walk straight.
    expect:
      act: suggest
      matches: fixed point|bench
  - say: Salamat po, thank you.
    expect:
      act: welcome
- speaker: Hayley
  day: 3
  turns:
  - say: My son is dizzy with excitement, he can't wait to see Santa.
    expect:
      not_act: suggest
      not_matches: fixed point|bench
expect_knowledge:
- problem: son is feeling dizzy
  cause: may vomit
  solution: sit on the bench and look at one fixed point
