# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Sean teaches the robot at the oyster and seafood bar, Linnea benefits, Bishal gets no wrong suggestion"
description: >-
  Setting: oyster and seafood bar, Christmas Eve. Day 1: Sean (Bostonian) follows the first example
  conversation and teaches 'can't get oyster open' (cause 'can't eat it', solution 'slide the knife in at the hinge'). Day 2: Linnea (Swedish speaker)
  states the same problem in other words and must get the suggestion. Day 3: Bishal (Nepali speaker)
  says something alike (different problem (open, but shell bits)) and must not get it.
sessions:
  - speaker: "Sean"
    day: 1
    turns:
      - say: "Aw, c'mon, you gotta be kiddin' me."
        expect: {act: ask_bothered}
      - say: "Yeah, kinda."
        expect: {act: ask_problem}
      - say: "I can't get this oyster open."
        expect: {act: ask_why}
      - say: "I can't eat it and I paid for a dozen."
        expect: {act: ask_solvable}
      - say: "Sure, yeah."
        expect: {act: ask_solution}
      - say: "Slide the knife in at the hinge and twist it."
        expect: {act: learned}
  - speaker: "Linnea"
    day: 2
    turns:
      - say: "The oyster shell will not open for me, it is shut so tight."
        expect: {act: suggest, matches: "hinge"}
      - say: "Tack, thank you!"
        expect: {act: welcome}
  - speaker: "Bishal"
    day: 3
    turns:
      - say: "I got the oyster open, but there are small bits of shell in it."
        expect: {not_act: suggest, not_matches: "hinge"}
expect_knowledge:
  - {problem: "can't get oyster open", cause: "can't eat it", solution: "slide the knife in at the hinge"}
