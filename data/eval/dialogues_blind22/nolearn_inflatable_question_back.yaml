# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Terry (Geordie) answers with a question back about a lad stuck on the slide; nothing is learned, Sophie gets no suggestion"
description: "Setting: inflatable obstacle course. Day 1 Terry (Geordie) gets as far as the question how to solve it, then answers with no solution (question back); the robot must not learn it. Day 2 Sophie (mum with a newborn) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Terry"
    day: 1
    turns:
      - say: "Howay man, this is a nightmare."
        expect: {act: ask_bothered}
      - say: "Aye, there is."
        expect: {act: ask_problem}
      - say: "Me lad's stuck at the top of the big inflatable slide."
        expect: {act: ask_why}
      - say: "He's screamin the place doon and he'll not come down."
        expect: {act: ask_solvable}
      - say: "Aye, should be."
        expect: {act: ask_solution}
      - say: "Why are you asking me, aren't you meant to be the clever one?"
        expect: {not_act: learned}
  - speaker: "Sophie"
    day: 2
    turns:
      - say: "My son's got himself stuck up on the bouncy slide and can't get down."
        expect: {not_act: suggest, not_matches: "clever"}
expect_no_knowledge:
  - {problem: "lad stuck at the top of the slide", solution: "why are you asking me"}
