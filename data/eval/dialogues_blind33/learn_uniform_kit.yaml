# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Rumana teaches that PE kit lost at school wants name labels; Jean benefits"
description: "School uniform shop. A Bangladeshi Bengali mother teaches; a Fife miner's widow says her granddaughter's gym shorts vanish; a shy twelve-year-old finds the PE top sold out, a different trouble."
sessions:
  - speaker: "Rumana"
    day: 1
    turns:
      - say: "Ufff, what a day, honestly."
        expect: {act: ask_bothered}
      - say: "Yes, actually there is something."
        expect: {act: ask_problem}
      - say: "My son's PE clothes keep getting lost at school."
        expect: {act: ask_why}
      - say: "I will have to buy the whole kit again and it is costing too much."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "By sewing name labels into every piece."
        expect: {act: learned}
  - speaker: "Jean"
    day: 2
    turns:
      - say: "Ma granddaughter comes hame every week minus her gym shorts, they just vanish aff the pegs."
        expect: {act: suggest, matches: "label"}
      - say: "Oh that's grand, thank you hen."
        expect: {act: welcome}
  - speaker: "Ollie"
    day: 3
    turns:
      - say: "um the PE top in my size is sold out and i start back in january"
        expect: {not_act: suggest, not_matches: "label"}
expect_knowledge:
  - {problem: "PE clothes get lost at school", cause: "buy the whole kit again", solution: "sew name labels into every piece"}
