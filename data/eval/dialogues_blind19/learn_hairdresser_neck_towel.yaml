# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Hairdresser's wash basin: neck hurts on the sink, put a rolled-up towel under it"
description: "Sophie (teenager texting) teaches that her neck hurts on the sink and a rolled-up towel under the neck helps; Glenda (Black Country) has the same sore neck; Ravi's trouble is water that is too hot."
sessions:
  - speaker: Sophie
    day: 1
    turns:
      - say: "ugh this is so grim ngl"
        expect: {act: ask_bothered}
      - say: "ya it is"
        expect: {act: ask_problem}
      - say: "my neck really hurts on this sink"
        expect: {act: ask_why}
      - say: "i wont be able to sit through the wash"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "put a rolled up towel under ur neck"
        expect: {act: learned}
  - speaker: Glenda
    day: 2
    turns:
      - say: "Ooh, my neck don't half hurt on this sink, bab."
        expect: {act: suggest, matches: "towel"}
      - say: "Ta, bab."
        expect: {act: welcome}
  - speaker: Ravi
    day: 3
    turns:
      - say: "The water in this sink is far too hot on my head."
        expect: {not_act: suggest, not_matches: "towel"}
expect_knowledge:
  - {problem: "neck hurts on the sink", cause: "won't be able to sit through the wash", solution: "put a rolled up towel under your neck"}
