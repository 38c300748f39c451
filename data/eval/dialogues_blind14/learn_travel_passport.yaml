name: "blind14 travel agent: a passport running out, pay for the fast track renewal"
description: >-
  Written blind on 2026-12-24. Sue, at the travel agent, teaches that a passport
  running out next month means you can't go on holiday, and that the fast track
  renewal is the answer. On day 2 Hamza says his passport expires in a few weeks and
  they fly in February, and must be offered the fast track. On day 3 Olwen has just
  picked up her new passport in time, trouble already over, and must not get a
  suggestion.
sessions:
  - speaker: Sue
    day: 1
    turns:
      - say: "I'm so fed up."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My passport runs out next month."
        expect: {act: ask_why}
      - say: "I can't go on holiday."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By paying for the fast track renewal."
        expect: {act: learned}
  - speaker: Hamza
    day: 2
    turns:
      - say: "My passport expires in about three weeks and we're flying to Tenerife in February."
        expect: {act: suggest, matches: "fast|renew"}
      - say: "Thank you very much."
        expect: {act: welcome}
  - speaker: Olwen
    day: 3
    turns:
      - say: "I've just picked up my new passport, it came in time after all, isn't it."
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "pay for the fast track renewal"}
