# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Gaming shop tournament: a non-answer is not learned"
description: "Jayden (teenager texting) has a dead controller battery; asked how to solve it he has no idea. Nothing may be learned and Zara gets no suggestion."
sessions:
  - speaker: Jayden
    day: 1
    turns:
      - say: "bruh this is so annoying"
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "my controller battery is dead"
        expect: {act: ask_why}
      - say: "ill get kicked out the tournament"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "no idea tbh"
        expect: {not_act: learned}
  - speaker: Zara
    day: 2
    turns:
      - say: "My controller's battery has died."
        expect: {not_act: suggest, not_matches: "tbh"}
expect_no_knowledge:
  - {problem: "controller battery is dead", solution: "no idea"}
