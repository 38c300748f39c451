# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Nigerian shopper teaches that the fish foot spa helps aching feet
description: 'Setting: fish foot spa. Teacher speaks Nigerian English; day 2 a Yorkshire woman says her feet are throbbing; day 3 wet feet from a puddle is a different foot trouble.'
sessions:
- speaker: Emeka
  day: 1
  turns:
  - say: Ah ah, this thing is annoying me o.
    expect:
      act: ask_bothered
  - say: Yes o, something is worrying me.
    expect:
      act: ask_problem
  - say: My feet are paining me too much.
    expect:
      act: ask_why
  - say: I cannot continue shopping for my children's presents.
    expect:
      act: ask_solvable
  - say: Yes, it is possible.
    expect:
      act: ask_solution
  - say: Go and sit in the fish foot spa for fifteen minutes, it refreshes the legs.
    expect:
      act: learned
- speaker: Maureen
  day: 2
  turns:
  - say: Me feet are throbbing, I've been traipsing round since nine.
    expect:
      act: suggest
      matches: foot spa|fish
  - say: Ta love, I might just do that.
    expect:
      act: welcome
- speaker: Tomasz
  day: 3
  turns:
  - say: My feet are soaking wet from the puddle in the car park.
    expect:
      not_act: suggest
      not_matches: foot spa|fish
expect_knowledge:
- problem: feet are paining
  cause: cannot continue shopping
  solution: sit in the fish foot spa
