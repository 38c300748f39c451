name: "Jodie teaches about a fresh tattoo sticking to clothes, Dwayne benefits, Priya's itchy tattoo is different"
description: "Tattoo and piercing studio. Paraphrase in Jamaican patois; near miss is an itchy tattoo, not a sticking one. Written blind, 2026-12-24."
sessions:
  - speaker: "Jodie"
    day: 1
    turns:
      - say: "Ugh, I'm so fed up."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My new tattoo keeps sticking to my sleeve."
        expect: {act: ask_why}
      - say: "It'll pull the scab off."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By wrapping it in cling film for the first night."
        expect: {act: learned}
  - speaker: "Dwayne"
    day: 2
    turns:
      - say: "Mi new tattoo keep stickin to mi shirt, man."
        expect: {act: suggest, matches: "cling"}
      - say: "Bless up, thank you."
        expect: {act: welcome}
  - speaker: "Priya"
    day: 3
    turns:
      - say: "My new tattoo is really itchy."
        expect: {not_act: suggest, not_matches: "cling"}
expect_knowledge:
  - {solution: "wrap it in cling film for the first night"}
