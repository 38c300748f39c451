name: "blind12: a melting ice cream, the teacher answers with a joke"
description: "Written blind on 2026-12-24. Liam gets as far as How? and jokes about a penguin; nothing may be learned, so Beata, whose cone is dripping down her arm, gets no suggestion."
sessions:
  - speaker: "Liam"
    day: 1
    turns:
      - say: "Argh, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "My ice cream is melting everywhere."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'm getting all sticky."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Ask a penguin to hold it for you, ha ha."
        expect: {not_act: learned}
  - speaker: "Beata"
    day: 2
    turns:
      - say: "This cone's dripping right down my arm."
        expect: {not_act: suggest, not_matches: "penguin"}
expect_no_knowledge:
  - {solution: "ask a penguin to hold it"}
