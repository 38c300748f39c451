# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Tereza teaches the robot at the smoothie bar, Nuwan benefits, Ana gets no wrong suggestion"
description: >-
  Setting: smoothie bar, Christmas Eve. Day 1: Tereza (Czech speaker) follows the first example
  conversation and teaches 'smoothie too thick' (cause 'can't drink it', solution 'blend in a splash of apple juice'). Day 2: Nuwan (Sri Lankan speaker)
  states the same problem in other words and must get the suggestion. Day 3: Ana (Colombian speaker)
  says something alike (different problem (too sweet, not too thick)) and must not get it.
sessions:
  - speaker: "Tereza"
    day: 1
    turns:
      - say: "Ach, this is so frustrating."
        expect: {act: ask_bothered}
      - say: "Yes, a bit."
        expect: {act: ask_problem}
      - say: "My smoothie is too thick, I can't get it up the straw."
        expect: {act: ask_why}
      - say: "I can't drink it."
        expect: {act: ask_solvable}
      - say: "Yes, sure."
        expect: {act: ask_solution}
      - say: "Ask them to blend in a splash of apple juice."
        expect: {act: learned}
  - speaker: "Nuwan"
    day: 2
    turns:
      - say: "This shake is so thick, nothing is coming through the straw."
        expect: {act: suggest, matches: "juice"}
      - say: "Oh, thank you, I will do that."
        expect: {act: welcome}
  - speaker: "Ana"
    day: 3
    turns:
      - say: "My smoothie is way too sweet for me."
        expect: {not_act: suggest, not_matches: "juice"}
expect_knowledge:
  - {problem: "smoothie too thick", cause: "can't drink it", solution: "blend in a splash of apple juice"}
