# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Nan teaches that the hire desk lends mobility scooters for bad knees
description: 'Setting: wheelchair and scooter hire desk. Teacher is a nan shopping with her grandson; day 2 another older man says his legs are giving up; day 3 a grazed knee is a different knee trouble.'
sessions:
- speaker: Nan Pat
  day: 1
  turns:
  - say: Ooh, I don't know, it's all a bit much, love.
    expect:
      act: ask_bothered
  - say: Well, yes, since you ask.
    expect:
      act: ask_problem
  - say: My knees are bad and I can't walk far.
    expect:
      act: ask_why
  - say: I'll never get round all the shops for our Liam's presents.
    expect:
      act: ask_solvable
  - say: I should think so, duck.
    expect:
      act: ask_solution
  - say: Borrow a mobility scooter from the hire desk by the car park doors.
    expect:
      act: learned
- speaker: Stan
  day: 2
  turns:
  - say: Me legs are giving up on me, I can't manage much walking these days.
    expect:
      act: suggest
      matches: scooter
  - say: That's grand, ta very much.
    expect:
      act: welcome
- speaker: Liam
  day: 3
  turns:
  - say: My knee's all grazed, I fell over outside.
    expect:
      not_act: suggest
      not_matches: scooter
expect_knowledge:
- problem: knees are bad
  cause: never get round all the shops
  solution: borrow a mobility scooter
