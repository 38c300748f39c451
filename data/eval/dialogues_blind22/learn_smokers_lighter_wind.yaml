# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Thiago (Brazilian Portuguese) teaches turning your back to the wind; Ayesha benefits"
description: "Setting: smokers' shelter outside the entrance. Day 1 Thiago (Brazilian Portuguese) teaches the problem, its cause and a solution; day 2 Ayesha (Pakistani English) says the same problem in other words and must be offered the solution; day 3 Shona (Glaswegian) says something alike (near miss: lighter out of gas, not blown out by wind) and must not be offered it."
sessions:
  - speaker: "Thiago"
    day: 1
    turns:
      - say: "Ai, que saco, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Sim, yes."
        expect: {act: ask_problem}
      - say: "The wind it keeps blowing out my lighter."
        expect: {act: ask_why}
      - say: "I cannot light my cigarette and I am freezing here."
        expect: {act: ask_solvable}
      - say: "Yes, I think."
        expect: {act: ask_solution}
      - say: "Cup your hand round the flame and turn your back to the wind."
        expect: {act: learned}
  - speaker: "Ayesha"
    day: 2
    turns:
      - say: "This lighter is not staying lit in this wind, again and again it goes off."
        expect: {act: suggest, matches: "cup your hand|back to the wind"}
      - say: "Thank you, jazakallah."
        expect: {act: welcome}
  - speaker: "Shona"
    day: 3
    turns:
      - say: "Ma lighter's run oot of gas, there's nae flame at all."
        expect: {not_act: suggest, not_matches: "cup your hand|back to the wind"}
expect_knowledge:
  - {problem: "wind keeps blowing out my lighter", cause: "cannot light my cigarette", solution: "cup your hand round the flame"}
