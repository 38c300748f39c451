# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Lisl teaches an antihistamine for cat-itchy eyes, Oyuna benefits
description: >
  Cat café. Day 1 an Austrian speaker teaches that the cats make her eyes itchy, so she can't
  stop rubbing them, and that you take an antihistamine tablet. Day 2 a Mongolian learner says
  her eyes are "very itching" since she came in with the cats. Day 3 a Colombian speaker says
  the cats made her sister's eyes itchy, but the sister has gone home: someone not here.
sessions:
  - speaker: Lisl
    day: 1
    turns:
      - say: "Oje, this is not so nice."
        expect: {act: ask_bothered}
      - say: "Yes, a bit, to be honest."
        expect: {act: ask_problem}
      - say: "The cats make my eyes itchy."
        expect: {act: ask_why}
      - say: "I can't stop rubbing them."
        expect: {act: ask_solvable}
      - say: "Yes, of course."
        expect: {act: ask_solution}
      - say: "Take an antihistamine tablet."
        expect: {act: learned}
  - speaker: Oyuna
    day: 2
    turns:
      - say: "My eyes are very itching since I come in here with these cats."
        expect: {act: suggest, matches: "antihistamine"}
      - say: "Thank you, very kind."
        expect: {act: welcome}
  - speaker: Fernanda
    day: 3
    turns:
      - say: "The cats made my sister's eyes all itchy, but she already went home."
        expect: {not_act: suggest, not_matches: "antihistamine"}
expect_knowledge:
  - {problem: "cats make my eyes itchy", cause: "can't stop rubbing them", solution: "take an antihistamine"}
