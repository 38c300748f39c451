# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Imran (Pakistani English) teaches free tap water at the cafe when the fountain is dry; Shona benefits"
description: "Setting: drinking fountain. Day 1 Imran (Pakistani English) teaches the problem, its cause and a solution; day 2 Shona (Glaswegian) says the same problem in other words and must be offered the solution; day 3 Ted (farmer) says something alike (near miss: warm water, not no water) and must not be offered it."
sessions:
  - speaker: "Imran"
    day: 1
    turns:
      - say: "Yaar, this is too much, honestly."
        expect: {act: ask_bothered}
      - say: "Yes yes, something is there."
        expect: {act: ask_problem}
      - say: "The drinking fountain is not giving any water."
        expect: {act: ask_why}
      - say: "My children are very thirsty and they will start crying."
        expect: {act: ask_solvable}
      - say: "Yes, of course it is possible."
        expect: {act: ask_solution}
      - say: "Ask the cafe next to it, they give tap water for free."
        expect: {act: learned}
  - speaker: "Shona"
    day: 2
    turns:
      - say: "That fountain's bust, there's no a drop comin oot of it."
        expect: {act: suggest, matches: "tap water"}
      - say: "Magic, cheers pal."
        expect: {act: welcome}
  - speaker: "Ted"
    day: 3
    turns:
      - say: "The water out of that fountain's coming out warm as bathwater."
        expect: {not_act: suggest, not_matches: "tap water"}
expect_knowledge:
  - {problem: "drinking fountain not giving water", cause: "children are thirsty", solution: "ask the cafe for free tap water"}
