name: "Bev teaches the robot about the grotto queue; Kez gets the suggestion; Dot's wait is already over"
description: >
  Blind suite (written 24 December 2026). Christmas eve, Santa's grotto. Day 2 says the same
  problem with "line" for queue, "father christmas" for Santa and "enormous" for massive.
  Day 3 is the same trouble already over.
sessions:
  - speaker: Bev
    day: 1
    turns:
      - say: "Oh, this is so annoying."
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "The queue for Santa's grotto is massive."
        expect: {act: ask_why}
      - say: "The kids will get bored and start kicking off."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By booking a time slot at the grotto desk."
        expect: {act: learned}
  - speaker: Kez
    day: 2
    turns:
      - say: "the line for father christmas is enormous, we've hardly moved 😩"
        expect: {act: suggest, matches: "slot|book"}
      - say: "oh brill, thanks"
        expect: {act: welcome}
  - speaker: Dot
    day: 3
    turns:
      - say: "the queue for santa was mad earlier but we're through now, she loved it"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "book a time slot at the grotto desk"}
