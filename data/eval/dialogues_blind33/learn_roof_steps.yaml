# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Kev teaches that icy steps want rock salt; Alan benefits"
description: "The mall roof garden in frost. A Christmas-Day delivery driver on his break teaches; a man recovering from a stroke types slowly that the stairs are slippy and frozen; a Kazakh speaker finds the steps already gritted, trouble already over."
sessions:
  - speaker: "Kev"
    day: 1
    turns:
      - say: "Oh, man. Tonight, honestly."
        expect: {act: ask_bothered}
      - say: "Yeah, go on then, something is."
        expect: {act: ask_problem}
      - say: "The steps up to the roof garden are covered in ice."
        expect: {act: ask_why}
      - say: "Someone's going to slip and crack their head open."
        expect: {act: ask_solvable}
      - say: "Yeah, easy."
        expect: {act: ask_solution}
      - say: "Spread rock salt on the steps."
        expect: {act: learned}
  - speaker: "Alan"
    day: 2
    turns:
      - say: "the   stairs   to the roof   are   slippy   all   frozen"
        expect: {act: suggest, matches: "salt"}
      - say: "thank    you"
        expect: {act: welcome}
  - speaker: "Daniyar"
    day: 3
    turns:
      - say: "The roof garden steps were icy this morning, but the staff put grit and now is fine."
        expect: {not_act: suggest, not_matches: "salt"}
expect_knowledge:
  - {problem: "steps covered in ice", cause: "someone will slip", solution: "spread rock salt on the steps"}
