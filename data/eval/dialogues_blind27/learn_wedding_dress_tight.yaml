# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Hannah learns about a too-tight wedding dress, Yadira benefits, Elina's too-long hem is different"
description: >
  Wedding dress shop. A pregnant bride teaches that a dress too tight round the bump means she can't
  breathe, solved by having the seamstress let out the side seams. A Puerto Rican speaker's gown
  won't zip up, it's too snug; a Latvian speaker's dress is too long, a near miss.
sessions:
  - speaker: Hannah
    day: 1
    turns:
      - say: "Honestly, I could just cry."
        expect: {act: ask_bothered}
      - say: "Yes, a bit."
        expect: {act: ask_problem}
      - say: "The wedding dress is too tight round my bump."
        expect: {act: ask_why}
      - say: "I won't be able to breathe on the day."
        expect: {act: ask_solvable}
      - say: "Yes, I think it can."
        expect: {act: ask_solution}
      - say: "Get the seamstress to let out the side seams."
        expect: {act: learned}
  - speaker: Yadira
    day: 2
    turns:
      - say: "Ay bendito, this gown won't zip up, it's way too snug on me."
        expect: {act: suggest, matches: "seam"}
      - say: "Gracias, thank you so much!"
        expect: {act: welcome}
  - speaker: Elina
    day: 3
    turns:
      - say: "The dress is much too long, I keep stepping on the bottom of it."
        expect: {not_act: suggest, not_matches: "seam"}
expect_knowledge:
  - {problem: "the wedding dress is too tight", cause: "not be able to breathe", solution: "let out the side seams"}
