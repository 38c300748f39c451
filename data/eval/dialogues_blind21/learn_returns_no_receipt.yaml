# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Olga teaches about no receipt for my gift at the last-minute gift returns desk, Marie benefits"
description: "Setting: last-minute gift returns desk. Teacher Olga (Russian learner of English) on day 1; Marie (Canadian) states the same problem in other words on day 2; Yusuf (Arabic learner of English) on day 3 is a near miss: has the receipt; the gift is broken."
sessions:
  - speaker: "Olga"
    turns:
      - say: "This is crazy situation."
        expect: {act: ask_bothered}
      - say: "Yes, something is."
        expect: {act: ask_problem}
      - say: "I have no receipt for my gift."
        expect: {act: ask_why}
      - say: "The shop will not give me refund."
        expect: {act: ask_solvable}
      - say: "Maybe yes."
        expect: {act: ask_solution}
      - say: "Ask for a gift card instead of a refund."
        expect: {act: learned}
  - speaker: "Marie"
    day: 2
    turns:
      - say: "I've lost the receipt for this present, eh."
        expect: {act: suggest, matches: "gift card"}
      - say: "Oh, thanks so much."
        expect: {act: welcome}
  - speaker: "Yusuf"
    day: 3
    turns:
      - say: "I have the receipt but the gift is broken inside the box."
        expect: {not_act: suggest, not_matches: "gift card"}
expect_knowledge:
  - {problem: "no receipt for my gift", cause: "not give me refund", solution: "ask for a gift card"}
