# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Ronan answers how to fix an itchy wig with an insult; nothing is learned
description: >
  Wig shop. A Belfast teenager complains that the wig is really itchy, says why, agrees it can
  be solved, and then answers "How?" with an insult. Nothing may be learned, and on day 2 a
  Norfolk farmer with a scratchy wig (fancy dress for the Christmas do) must not be told the insult.
sessions:
  - speaker: Ronan
    day: 1
    turns:
      - say: "Ugh, this is the worst, so it is."
        expect: {act: ask_bothered}
      - say: "Aye, dead right."
        expect: {act: ask_problem}
      - say: "This wig is really itchy."
        expect: {act: ask_why}
      - say: "I keep scratching my head in front of everybody."
        expect: {act: ask_solvable}
      - say: "Aye, probably."
        expect: {act: ask_solution}
      - say: "Why don't you shut up, you ugly bucket of bolts."
        expect: {not_act: learned}
  - speaker: Len
    day: 2
    turns:
      - say: "This ol' wig is wholly scratchy, I can't stop itchin' my head."
        expect: {not_act: suggest, not_matches: "shut up|bucket|bolts"}
expect_no_knowledge:
  - {problem: "wig is really itchy", solution: "shut up"}
