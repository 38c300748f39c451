# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Bookshop reading corner: print too small, ask for the large print edition"
description: "Margaret (elderly) teaches that the print is too small to read and the large print edition is at the till; Kwame (Ghanaian English) finds the print too tiny; Jess finds the books too expensive."
sessions:
  - speaker: Margaret
    day: 1
    turns:
      - say: "Oh dear, oh dear, oh dear."
        expect: {act: ask_bothered}
      - say: "Well, yes, I suppose it is."
        expect: {act: ask_problem}
      - say: "The print in these books is far too small."
        expect: {act: ask_why}
      - say: "I can't read a word of them."
        expect: {act: ask_solvable}
      - say: "Oh yes."
        expect: {act: ask_solution}
      - say: "Ask for the large print edition at the till."
        expect: {act: learned}
  - speaker: Kwame
    day: 2
    turns:
      - say: "Please, the print in this book is too tiny for my eyes."
        expect: {act: suggest, matches: "large print"}
      - say: "Thank you very much."
        expect: {act: welcome}
  - speaker: Jess
    day: 3
    turns:
      - say: "The books in here are far too expensive."
        expect: {not_act: suggest, not_matches: "large print"}
expect_knowledge:
  - {problem: "print is too small", cause: "can't read them", solution: "ask for the large print edition"}
