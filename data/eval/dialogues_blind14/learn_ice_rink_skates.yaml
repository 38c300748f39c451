name: "blind14 ice rink: hire skates hurting the ankles, ask for a smaller size"
description: >-
  Written blind on 2026-12-24. Liam, an Australian backpacker at the mall ice rink,
  teaches that hire skates hurting your ankles stop you skating properly, and that the
  fix is a smaller size from the counter. On day 2 Chloe says her rental boots are
  killing her ankles and must be offered the smaller size. On day 3 a very polite
  elderly man, Mr Ellis, mentions an ankle he twisted on the ice years ago, trouble
  long over, and must not get a suggestion.
sessions:
  - speaker: Liam
    day: 1
    turns:
      - say: "Strewth, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The hire skates are hurting my ankles."
        expect: {act: ask_why}
      - say: "I can't skate properly."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking for a smaller size at the counter."
        expect: {act: learned}
  - speaker: Chloe
    day: 2
    turns:
      - say: "My ankles are in agony in these rental boots from the rink."
        expect: {act: suggest, matches: "smaller|size"}
      - say: "Oh, thank you."
        expect: {act: welcome}
  - speaker: Mr Ellis
    day: 3
    turns:
      - say: "I twisted my ankle on this very ice some years ago, though I'm quite recovered now, thank you."
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "ask for a smaller size at the counter"}
