# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Gary teaches about a dripping kebab, Jaden benefits"
description: "Kebab shop. A Hull docker teaches; a London teenager says his doner is leaking down his sleeve; a Yoruba speaker finds the shop has run out of garlic sauce (a different trouble)."
sessions:
  - speaker: "Gary"
    day: 1
    turns:
      - say: "Oh, nah. This is a right carry-on, this."
        expect: {act: "ask_bothered"}
      - say: "Aye, there is."
        expect: {act: "ask_problem"}
      - say: "My kebab is dripping garlic sauce all over."
        expect: {act: "ask_why"}
      - say: "It'll go all down me good coat."
        expect: {act: "ask_solvable"}
      - say: "Aye, course it is."
        expect: {act: "ask_solution"}
      - say: "Ask them to wrap it in foil."
        expect: {act: "learned"}
  - speaker: "Jaden"
    day: 2
    turns:
      - say: "Bruv this doner is leaking sauce all down my sleeve, it's bare messy."
        expect: {act: "suggest", matches: "foil"}
      - say: "Cheers fam, safe."
        expect: {act: "welcome"}
  - speaker: "Tunde"
    day: 3
    turns:
      - say: "Abeg, the kebab shop don finish their garlic sauce, none left at all."
        expect: {not_act: "suggest", not_matches: "foil"}
expect_knowledge:
  - {problem: "kebab dripping garlic sauce", cause: "go all down my good coat", solution: "wrap it in foil"}
