# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Arthur teaches about turkey too big for the oven at the turkey and ham pre-order counter at the food hall, Jack benefits"
description: "Setting: turkey and ham pre-order counter at the food hall. Teacher Arthur (elderly man with his wife who has dementia) on day 1; Jack (Cumbrian) states the same problem in other words on day 2; Lorraine (paid carer) on day 3 is a near miss: the opposite size trouble (too small)."
sessions:
  - speaker: "Arthur"
    turns:
      - say: "Oh dear, oh dear."
        expect: {act: ask_bothered}
      - say: "Well, yes."
        expect: {act: ask_problem}
      - say: "The turkey is too big for our oven."
        expect: {act: ask_why}
      - say: "We'll not get the Christmas dinner cooked."
        expect: {act: ask_solvable}
      - say: "Yes, I hope so."
        expect: {act: ask_solution}
      - say: "Ask the butcher to cut it in half."
        expect: {act: learned}
  - speaker: "Jack"
    day: 2
    turns:
      - say: "This bird's ower big, it'll nivver fit in t'oven."
        expect: {act: suggest, matches: "half"}
      - say: "Cheers, thanks."
        expect: {act: welcome}
  - speaker: "Lorraine"
    day: 3
    turns:
      - say: "The turkey's too small for all of us, there's fourteen coming."
        expect: {not_act: suggest, not_matches: "half"}
expect_knowledge:
  - {problem: "turkey too big for the oven", cause: "not get the dinner cooked", solution: "ask the butcher to cut it in half"}
