# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Thandi at the phone shop teaches about a flat battery; Mihai benefits; running on empty is a different problem"
description: >
  Thandi (South African) teaches that an almost flat phone battery means she can't call her lift
  home, and that charging it at the free charging lockers by the phone shop solves it. Next day Mihai
  (Romanian learner of English) says his telephone has three percent and must be told to charge it.
  On day 3 Jo is "running on empty" from lack of sleep: tiredness, not a battery.
sessions:
  - speaker: Thandi
    day: 1
    turns:
      - say: "Eish, what a day."
        expect: {act: ask_bothered}
      - say: "Ja, for sure."
        expect: {act: ask_problem}
      - say: "My phone's battery is almost flat."
        expect: {act: ask_why}
      - say: "I won't be able to call my lift home."
        expect: {act: ask_solvable}
      - say: "Ja, definitely."
        expect: {act: ask_solution}
      - say: "Charge it at the free charging lockers by the phone shop."
        expect: {act: learned}
  - speaker: Mihai
    day: 2
    turns:
      - say: "My telephone has only three percent, it will die soon."
        expect: {act: suggest, matches: "charg"}
      - say: "Thank you, thank you."
        expect: {act: welcome}
  - speaker: Jo
    day: 3
    turns:
      - say: "I'm running on empty today, I didn't sleep a wink last night."
        expect: {not_act: suggest, not_matches: "charg"}
expect_knowledge:
  - {problem: "phone battery is almost flat", cause: "not be able to call my lift home", solution: "charge it at the free charging lockers by the phone shop"}
