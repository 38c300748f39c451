name: "Bernadette teaches the laundrette robot about damp washing, Kayleigh benefits, Graham's shrunk jumper is different"
description: "Laundrette on Christmas Eve. Paraphrase in texting style; near miss is a different dryer problem (shrinking, not damp). Written blind, 2026-12-24."
sessions:
  - speaker: "Bernadette"
    day: 1
    turns:
      - say: "Ah, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The tumble dryer leaves all my washing damp."
        expect: {act: ask_why}
      - say: "My clothes will smell musty."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By cleaning the fluff filter before you start."
        expect: {act: learned}
  - speaker: "Kayleigh"
    day: 2
    turns:
      - say: "dryers done 40 mins n my towels are still damp"
        expect: {act: suggest, matches: "filter"}
      - say: "ta very much"
        expect: {act: welcome}
  - speaker: "Graham"
    day: 3
    turns:
      - say: "The dryer's shrunk my best wool jumper."
        expect: {not_act: suggest, not_matches: "filter"}
expect_knowledge:
  - {solution: "clean the fluff filter before you start"}
