# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Kavitha teaches the robot at the laptop and headphone store, Kevin benefits, Milan gets no wrong suggestion"
description: >-
  Setting: laptop and headphone store, Christmas Eve. Day 1: Kavitha (Tamil speaker) follows the first example
  conversation and teaches 'laptop battery nearly dead' (cause 'cannot finish my slides', solution 'charge it at the charging bench'). Day 2: Kevin (Bostonian)
  states the same problem in other words and must get the suggestion. Day 3: Milan (Czech speaker)
  says something alike (same trouble, already over) and must not get it.
sessions:
  - speaker: "Kavitha"
    day: 1
    turns:
      - say: "Aiyo, what a day I am having."
        expect: {act: ask_bothered}
      - say: "Yes, yes."
        expect: {act: ask_problem}
      - say: "My laptop battery is nearly dead."
        expect: {act: ask_why}
      - say: "I cannot finish my slides for the meeting."
        expect: {act: ask_solvable}
      - say: "Yes, possible."
        expect: {act: ask_solution}
      - say: "Charge it at the free charging bench near the lifts."
        expect: {act: learned}
  - speaker: "Kevin"
    day: 2
    turns:
      - say: "My laptop's almost outta juice, wicked bad timin'."
        expect: {act: suggest, matches: "bench"}
      - say: "Nice, thanks a lot."
        expect: {act: welcome}
  - speaker: "Milan"
    day: 3
    turns:
      - say: "My laptop battery was empty this morning, but I charged it in the hotel, now it is full."
        expect: {not_act: suggest, not_matches: "bench"}
expect_knowledge:
  - {problem: "laptop battery nearly dead", cause: "cannot finish my slides", solution: "charge it at the charging bench"}
