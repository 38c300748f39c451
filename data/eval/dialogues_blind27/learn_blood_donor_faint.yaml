# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Gareth learns about feeling faint after giving blood, Kadri benefits, Morag's faintness is over"
description: >
  Blood donor van. A Cardiff bus driver teaches that feeling faint after giving blood means you could
  keel over, solved by sitting down and eating the biscuits from the van. An Estonian learner is
  woozy with a spinning head; a Highland Scot felt faint last week but is fine now.
sessions:
  - speaker: Gareth
    day: 1
    turns:
      - say: "Duw, what a day, honest."
        expect: {act: ask_bothered}
      - say: "Aye, there is, yeah."
        expect: {act: ask_problem}
      - say: "I feel faint after giving blood."
        expect: {act: ask_why}
      - say: "I could keel over on the escalator."
        expect: {act: ask_solvable}
      - say: "Yeah, easy."
        expect: {act: ask_solution}
      - say: "Sit down and eat a couple of the biscuits from the van."
        expect: {act: learned}
  - speaker: Kadri
    day: 2
    turns:
      - say: "I just donated blood and now my head is spinning, I feel very woozy."
        expect: {act: suggest, matches: "biscuit"}
      - say: "Thank you, aitah."
        expect: {act: welcome}
  - speaker: Morag
    day: 3
    turns:
      - say: "I came over all faint after giving blood last week, but I'm right as rain now."
        expect: {not_act: suggest, not_matches: "biscuit"}
expect_knowledge:
  - {problem: "feel faint after giving blood", cause: "keel over", solution: "sit down and eat biscuits"}
