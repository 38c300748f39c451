# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Omar teaches about cash machine charging a fee at the cash machine, Brenda benefits"
description: "Setting: cash machine. Teacher Omar (Arabic learner of English) on day 1; Brenda (Lancashire) states the same problem in other words on day 2; Dmitri (Russian learner of English) on day 3 is a near miss: same machine, different trouble (no money in the account)."
sessions:
  - speaker: "Omar"
    turns:
      - say: "Oh, this is not fair, really."
        expect: {act: ask_bothered}
      - say: "Yes, yes."
        expect: {act: ask_problem}
      - say: "This cash machine is charging a fee."
        expect: {act: ask_why}
      - say: "I pay two pounds every time I take my own money."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "Use the free machine inside the supermarket."
        expect: {act: learned}
  - speaker: "Brenda"
    day: 2
    turns:
      - say: "This hole in the wall wants paying just to get me own cash out."
        expect: {act: suggest, matches: "supermarket"}
      - say: "Ta, love."
        expect: {act: welcome}
  - speaker: "Dmitri"
    day: 3
    turns:
      - say: "This cash machine will not give me money, it says insufficient funds."
        expect: {not_act: suggest, not_matches: "supermarket"}
expect_knowledge:
  - {problem: "cash machine charging a fee", cause: "pay two pounds every time", solution: "use the free machine inside the supermarket"}
