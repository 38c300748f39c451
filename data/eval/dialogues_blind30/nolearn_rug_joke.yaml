# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A Dutch learner answers with a joke about a flying carpet; nothing is learned"
description: "Setting: rug shop. Day 1 Joost (Dutch learner) runs the learning dialogue up to the solution question, then answers with a joke (\"Ask a genie to make it fly, then it's a magic carpet, haha!\"), which must not be learned. Day 2 Cheryl (Texan) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Joost"
    day: 1
    turns:
      - say: "Pff, this is so stupid."
        expect: {act: ask_bothered}
      - say: "Yes, actually."
        expect: {act: ask_problem}
      - say: "My new rug slides all over the floor."
        expect: {act: ask_why}
      - say: "Somebody will slip on it and fall."
        expect: {act: ask_solvable}
      - say: "Yes, sure."
        expect: {act: ask_solution}
      - say: "Ask a genie to make it fly, then it's a magic carpet, haha!"
        expect: {not_act: learned}
  - speaker: "Cheryl"
    day: 2
    turns:
      - say: "My rug keeps skidding around on the laminate, y'all."
        expect: {not_act: suggest, not_matches: "genie|magic carpet"}
expect_no_knowledge:
  - {problem: "rug slides on the floor", solution: "ask a genie to make it fly"}
