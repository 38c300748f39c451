# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Rachel (deaf, types short sentences) teaches asking for a fork; Jaden benefits"
description: "Setting: noodle bar. Day 1 Rachel (deaf, types short sentences) teaches the problem, its cause and a solution; day 2 Jaden (teen) says the same problem in other words and must be offered the solution; day 3 Li Na (mainland Chinese learner) says something alike (near miss: a broken chopstick, not slippery noodles) and must not be offered it."
sessions:
  - speaker: "Rachel"
    day: 1
    turns:
      - say: "Annoying. Very."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "Chopsticks. Noodles keep slipping off."
        expect: {act: ask_why}
      - say: "Cannot eat. Soup goes cold."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Ask for a fork at the counter."
        expect: {act: learned}
  - speaker: "Jaden"
    day: 2
    turns:
      - say: "cant eat these noodles w chopsticks they just slide off lol"
        expect: {act: suggest, matches: "fork"}
      - say: "thx"
        expect: {act: welcome}
  - speaker: "Li Na"
    day: 3
    turns:
      - say: "My chopstick is broken, one piece snap in half."
        expect: {not_act: suggest, not_matches: "fork"}
expect_knowledge:
  - {problem: "noodles slipping off chopsticks", cause: "cannot eat", solution: "ask for a fork at the counter"}
