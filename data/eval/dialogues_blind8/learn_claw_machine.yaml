name: "Leon (a teenager) teaches the robot about the claw machine eating his coin; Mia gets the suggestion; Finn just lost fair and square"
description: >
  Blind suite (written 24 December 2026). Arcade. Day 2 says "grabber game" and "ate my quid";
  day 3 played and lost, which is no fault of the machine and gets no refund.
sessions:
  - speaker: Leon
    day: 1
    turns:
      - say: "bruh this is so annoying"
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "The claw machine swallowed my pound coin."
        expect: {act: ask_why}
      - say: "I lost my money and didn't get a go."
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "By asking the arcade attendant at the change desk for a refund."
        expect: {act: learned}
  - speaker: Mia
    day: 2
    turns:
      - say: "that grabber game just ate my quid and the claw never even moved"
        expect: {act: suggest, matches: "attendant|refund|change desk"}
      - say: "omg thanks"
        expect: {act: welcome}
  - speaker: Finn
    day: 3
    turns:
      - say: "I played the claw machine five times and didn't win anything"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "ask the arcade attendant at the change desk for a refund"}
