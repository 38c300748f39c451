# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Jewellery repair: broken necklace chain, bring it to the repair counter"
description: "João (Portuguese speaker) teaches that his necklace chain is broken so he cannot wear it to his sister's wedding, and the repair counter on level one fixes it; Fiona (Irish English) has a snapped chain; Pat's chain broke last month and was already fixed."
sessions:
  - speaker: João
    day: 1
    turns:
      - say: "Ai, is not good, not good at all."
        expect: {act: ask_bothered}
      - say: "Yes, is bothering me."
        expect: {act: ask_problem}
      - say: "The chain of my necklace is broken."
        expect: {act: ask_why}
      - say: "I cannot wear it to the wedding of my sister."
        expect: {act: ask_solvable}
      - say: "Yes, of course."
        expect: {act: ask_solution}
      - say: "Bring it to the repair counter on level one."
        expect: {act: learned}
  - speaker: Fiona
    day: 2
    turns:
      - say: "Ah no, the chain on my necklace has broken, so it has."
        expect: {act: suggest, matches: "repair counter"}
      - say: "Ah, thanks a million."
        expect: {act: welcome}
  - speaker: Pat
    day: 3
    turns:
      - say: "My necklace chain broke last month, but they fixed it here and it's good as new."
        expect: {not_act: suggest, not_matches: "repair counter"}
expect_knowledge:
  - {problem: "necklace chain is broken", cause: "cannot wear it to the wedding", solution: "bring it to the repair counter"}
