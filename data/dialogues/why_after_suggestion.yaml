name: "\"Why?\" after a suggestion names who taught it"
description: >
  Max teaches freezing on day 1. On day 2 Tina gets the suggestion and asks why: the robot explains
  who told it and when. "How do you know that?" works the same way.
sessions:
  - speaker: Max
    turns:
      - say: It's freezing in here!
        expect: {act: ask_why}
      - say: Because you get cold.
        expect: {act: ask_solvable}
      - say: Of course.
        expect: {act: ask_solution}
      - say: Wear a coat.
        expect: {act: learned}
  - speaker: Tina
    day: 2
    turns:
      - say: I am freezing.
        expect: {act: suggest, text: "In order to avoid getting cold, you should wear a coat."}
      - say: Why?
        expect:
          act: explain
          matches: "Max told me on 14 December 2026"
          problem: freezing
          solution: wear a coat
      - say: How do you know that?
        expect: {act: explain, matches: "Max"}
      - say: Thanks.
        expect: {act: welcome}
  - speaker: Ulf
    day: 3
    turns:
      - say: brr, I'm freezing
        expect: {act: suggest}
      - say: why is that?
        expect: {act: explain, matches: "Max told me on 14 December 2026.*One person has confirmed it\\."}
