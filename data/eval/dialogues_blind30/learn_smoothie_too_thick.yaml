# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A chef on a break teaches thinning a thick smoothie; a Bangladeshi (Sylheti) speaker benefits"
description: "Setting: smoothie bar. Day 1 Marco (chef on a break) teaches, in the pattern of the background's first conversation: problem 'smoothie too thick', cause 'can't suck it up the straw', solution 'blend in a splash of apple juice'. Day 2 Rahima (Bangladeshi (Sylheti) speaker) states the same problem in other words and must get the suggestion. Day 3 Chloe (teenager) has a near miss (too sour, not too thick) and must not get it."
sessions:
  - speaker: "Marco"
    day: 1
    turns:
      - say: "Ugh, that's all I need."
        expect: {act: ask_bothered}
      - say: "Yeah, kind of."
        expect: {act: ask_problem}
      - say: "My smoothie's too thick."
        expect: {act: ask_why}
      - say: "I can't suck any of it up the straw and my break's nearly over."
        expect: {act: ask_solvable}
      - say: "Yeah, course."
        expect: {act: ask_solution}
      - say: "Ask them to blend in a splash of apple juice."
        expect: {act: learned}
  - speaker: "Rahima"
    day: 2
    turns:
      - say: "This smoothie is thick like cement, brother."
        expect: {act: suggest, matches: "apple juice|splash"}
      - say: "Thank you, very kind."
        expect: {act: welcome}
  - speaker: "Chloe"
    day: 3
    turns:
      - say: "My smoothie's way too sour."
        expect: {not_act: suggest, not_matches: "apple juice|splash"}
expect_knowledge:
  - {problem: "smoothie too thick", cause: "can't suck it up the straw", solution: "blend in a splash of apple juice"}
