name: "blind14 post office: a long queue, use the parcel locker"
description: >-
  Written blind on 2026-12-24. Graham, grumpy at the post office counter, teaches that
  a long queue means missing the last collection, and that the parcel locker by the
  main entrance gets round it. On day 2 Precious says there are about thirty people
  waiting at the counter and must be offered the locker. On day 3 Dot queued this
  morning and has already posted everything, trouble over, and must not get a
  suggestion.
sessions:
  - speaker: Graham
    day: 1
    turns:
      - say: "Typical. Absolutely typical."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The queue at the post office is too long."
        expect: {act: ask_why}
      - say: "I will miss the last collection."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By using the parcel locker by the main entrance."
        expect: {act: learned}
  - speaker: Precious
    day: 2
    turns:
      - say: "There's about thirty people waiting at the post office counter and it's hardly moving."
        expect: {act: suggest, matches: "locker"}
      - say: "Thank you so much."
        expect: {act: welcome}
  - speaker: Dot
    day: 3
    turns:
      - say: "The post office queue was awful this morning, but it's all posted now, thank goodness."
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "use the parcel locker by the main entrance"}
