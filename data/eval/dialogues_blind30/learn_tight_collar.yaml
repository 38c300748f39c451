# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A Sheffield steelworker teaches a collar extender; an Iranian (Farsi) learner benefits"
description: "Setting: suit hire. Day 1 Dennis (Sheffield steelworker) teaches, in the pattern of the background's first conversation: problem 'shirt collar too tight', cause 'choking through the wedding', solution 'put a collar extender on the top button'. Day 2 Dariush (Iranian (Farsi) learner) states the same problem in other words and must get the suggestion. Day 3 Wayne (groom's brother) has a near miss (frayed collar, not tight collar) and must not get it."
sessions:
  - speaker: "Dennis"
    day: 1
    turns:
      - say: "Eh up, this is a right carry-on."
        expect: {act: ask_bothered}
      - say: "Aye, there is."
        expect: {act: ask_problem}
      - say: "This shirt collar's too tight on me."
        expect: {act: ask_why}
      - say: "I'll be choking all the way through our lass's wedding."
        expect: {act: ask_solvable}
      - say: "Aye, course."
        expect: {act: ask_solution}
      - say: "Stick a collar extender on the top button, they're a quid at the till."
        expect: {act: learned}
  - speaker: "Dariush"
    day: 2
    turns:
      - say: "The neck of this shirt is very small for me, I can not close it."
        expect: {act: suggest, matches: "extender"}
      - say: "Merci, thank you very much."
        expect: {act: welcome}
  - speaker: "Wayne"
    day: 3
    turns:
      - say: "The collar on this hire shirt is all frayed at the edge."
        expect: {not_act: suggest, not_matches: "extender"}
expect_knowledge:
  - {problem: "shirt collar too tight", cause: "choking through the wedding", solution: "put a collar extender on the top button"}
