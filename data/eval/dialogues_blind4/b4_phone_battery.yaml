name: Dev's phone dies, Priya's mobile runs out of battery and gets the charging tip
description: Terse young teacher, lower-case typing; the learner says it in other words. A car battery is a different problem.
sessions:
  - speaker: Dev
    turns:
      - say: "Oh no, my phone's dead."
        expect: {act: ask_why}
      - say: "cos i cant ring my wife to pick me up"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "charge it at the charging lockers by the food court"
        expect: {act: learned}
      - say: "cheers"
        expect: {act: welcome}
  - speaker: Priya
    day: 2
    turns:
      - say: "Ugh, my mobile's run out of battery 😩"
        expect: {act: suggest, matches: "charg.*locker|locker.*charg"}
      - say: "Oh brilliant, thanks!"
        expect: {act: welcome}
  - speaker: Ron
    day: 2
    turns:
      - say: "My car battery's flat."
        expect: {not_act: suggest, not_matches: "locker"}
expect_knowledge:
  - {solution: "charge it at the charging lockers by the food court"}
