name: "Pat teaches the robot about the broken bus ticket machine; Ahmed (a tourist) gets the suggestion; Yuki needs a different bus"
description: >
  Blind suite (written 24 December 2026). Bus station. Day 2 is a non-native speaker of English;
  day 3 is another visitor who has a ticket but does not know which bus to take.
sessions:
  - speaker: Pat
    day: 1
    turns:
      - say: "Argh, so annoying."
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "The ticket machine at the bus station is broken."
        expect: {act: ask_why}
      - say: "I'll miss my bus."
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By buying a ticket from the driver with contactless."
        expect: {act: learned}
  - speaker: Ahmed
    day: 2
    turns:
      - say: "excuse me, the machine it not give me ticket, and my bus is coming soon"
        expect: {act: suggest, matches: "driver|contactless"}
      - say: "thank you very much"
        expect: {act: welcome}
  - speaker: Yuki
    day: 3
    turns:
      - say: "please, I have ticket but I don't know which bus go to airport"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "buy a ticket from the driver with contactless"}
