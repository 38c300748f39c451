# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Azad teaches the robot at the vacuum cleaner demo, Tomas benefits, Sunita gets no wrong suggestion"
description: >-
  Setting: vacuum cleaner demo, Christmas Eve. Day 1: Azad (Kurdish taxi driver waiting for a fare) follows the first example
  conversation and teaches 'car vacuum stopped sucking' (cause 'customers complain', solution 'clean the filter'). Day 2: Tomas (Lithuanian speaker)
  states the same problem in other words and must get the suggestion. Day 3: Sunita (Nepali speaker)
  says something alike (different problem (loud, suction fine)) and must not get it.
sessions:
  - speaker: "Azad"
    day: 1
    turns:
      - say: "Ah, this thing, always the same story."
        expect: {act: ask_bothered}
      - say: "Yes, my friend."
        expect: {act: ask_problem}
      - say: "My car vacuum stopped sucking."
        expect: {act: ask_why}
      - say: "The seats stay full of crumbs and the customers complain."
        expect: {act: ask_solvable}
      - say: "Yes, of course."
        expect: {act: ask_solution}
      - say: "Empty the dust box and clean the filter."
        expect: {act: learned}
  - speaker: "Tomas"
    day: 2
    turns:
      - say: "My small hoover has no suction any more."
        expect: {act: suggest, matches: "filter"}
      - say: "Thanks, I will try it."
        expect: {act: welcome}
  - speaker: "Sunita"
    day: 3
    turns:
      - say: "My vacuum sucks fine, but it is very very loud."
        expect: {not_act: suggest, not_matches: "filter"}
expect_knowledge:
  - {problem: "car vacuum stopped sucking", cause: "customers complain", solution: "clean the filter"}
