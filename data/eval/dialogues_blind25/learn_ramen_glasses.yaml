# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Prakash teaches the robot at the ramen counter, Declan benefits, Anjali gets no wrong suggestion"
description: >-
  Setting: ramen counter, Christmas Eve. Day 1: Prakash (Nepali speaker) follows the first example
  conversation and teaches 'glasses steaming up' (cause 'cannot see what I am eating', solution 'push them up on your head'). Day 2: Declan (Bostonian)
  states the same problem in other words and must get the suggestion. Day 3: Anjali (Tamil speaker)
  says something alike (different problem (scratched, not steamed up)) and must not get it.
sessions:
  - speaker: "Prakash"
    day: 1
    turns:
      - say: "Aah, every time the same thing, so annoying."
        expect: {act: ask_bothered}
      - say: "Yes, little bit."
        expect: {act: ask_problem}
      - say: "My glasses are steaming up from the hot noodles."
        expect: {act: ask_why}
      - say: "I cannot see what I am eating."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "Push them up on your head while you eat."
        expect: {act: learned}
  - speaker: "Declan"
    day: 2
    turns:
      - say: "My specs keep foggin' up over this bowl, wicked annoyin'."
        expect: {act: suggest, matches: "head"}
      - say: "Oh, smart. Thanks, pal."
        expect: {act: welcome}
  - speaker: "Anjali"
    day: 3
    turns:
      - say: "My glasses are scratched and everything looks blurry to me."
        expect: {not_act: suggest, not_matches: "head"}
expect_knowledge:
  - {problem: "glasses steaming up", cause: "cannot see what I am eating", solution: "push them up on your head"}
