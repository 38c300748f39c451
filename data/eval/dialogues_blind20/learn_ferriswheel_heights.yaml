# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Filipino nurse teaches how to cope with fear of heights on the Ferris wheel
description: 'Setting: Ferris wheel on the mall square. Teacher speaks Filipino English; day 2 a German learner describes the same fear; day 3 the fear is already over.'
sessions:
- speaker: Maricel
  day: 1
  turns:
  - say: Hay naku, so nakakainis.
    expect:
      act: ask_bothered
  - say: Yes po, there is.
    expect:
      act: ask_problem
  - say: I'm scared of heights.
    expect:
      act: ask_why
  - say: I can't go up the Ferris wheel with my family.
    expect:
      act: ask_solvable
  - say: Yes, I think so po.
    expect:
      act: ask_solution
  - say: Sit in the middle of the gondola and don't look down, just look at the horizon.
    expect:
      act: learned
- speaker: Jürgen
  day: 2
  turns:
  - say: I have a big fear of high places, my legs go like jelly when I am up.
    expect:
      act: suggest
      matches: horizon|middle of the gondola
  - say: Thank you, this is very kind.
    expect:
      act: welcome
- speaker: Rosie
  day: 3
  turns:
  - say: I used to be terrified of heights but I did a course and I'm totally fine now.
    expect:
      not_act: suggest
      not_matches: horizon|middle of the gondola
expect_knowledge:
- problem: scared of heights
  cause: can't go up the Ferris wheel
  solution: look at the horizon
