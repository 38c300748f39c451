# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Alterations kiosk: trousers too long, get them hemmed"
description: "Mehmet (Turkish speaker) teaches that trousers that are too long make you trip, and the alterations kiosk hems them; Chloe (texting) has trousers way too long; Bernard's trousers are too tight."
sessions:
  - speaker: Mehmet
    day: 1
    turns:
      - say: "Tsk, what a day, what a day."
        expect: {act: ask_bothered}
      - say: "Yes, yes."
        expect: {act: ask_problem}
      - say: "My trousers are too long."
        expect: {act: ask_why}
      - say: "I will trip over them."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Get them hemmed at the alterations kiosk."
        expect: {act: learned}
  - speaker: Chloe
    day: 2
    turns:
      - say: "these trousers are way too long on me lol"
        expect: {act: suggest, matches: "\\bhem"}
      - say: "thank u!!"
        expect: {act: welcome}
  - speaker: Bernard
    day: 3
    turns:
      - say: "My trousers are too tight round the waist."
        expect: {not_act: suggest, not_matches: "\\bhem"}
expect_knowledge:
  - {problem: "trousers are too long", cause: "trip over them", solution: "get them hemmed at the alterations kiosk"}
