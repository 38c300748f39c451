# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Doughnut stand: a dad juggling three kids teaches about sticky hands; a Turkish visitor benefits"
description: >
  Setting: doughnut stand. Day 1 Rob (dad juggling three small kids) teaches: his hands are all sticky from the
  doughnuts -> he will get jam all over the buggy -> wash them in the toilets next to the stand. Day 2 Emre
  (Turkish) says his fingers are full of jam and sugar. Day 3 Maureen (Boston) complains the table is sticky:
  near miss (the table, not the hands).
sessions:
  - speaker: "Rob"
    day: 1
    turns:
      - say: "Jake, put that down. Oh for goodness' sake, this is a nightmare."
        expect: {act: "ask_bothered"}
      - say: "Yep, big time."
        expect: {act: "ask_problem"}
      - say: "My hands are all sticky from the doughnuts."
        expect: {act: "ask_why"}
      - say: "I'll get jam all over the buggy."
        expect: {act: "ask_solvable"}
      - say: "Yeah, should be."
        expect: {act: "ask_solution"}
      - say: "Wash them in the toilets next to the stand."
        expect: {act: "learned"}
  - speaker: "Emre"
    day: 2
    turns:
      - say: "Abi, my fingers are full of jam and sugar, very sticky."
        expect: {act: "suggest", matches: "wash them"}
      - say: "Sağ ol, thanks brother."
        expect: {act: "welcome"}
  - speaker: "Maureen"
    day: 3
    turns:
      - say: "The table by the doughnut stand is all sticky, it's gross."
        expect: {not_act: "suggest", not_matches: "wash them"}
expect_knowledge:
  - {problem: "hands sticky", cause: "get jam all over the buggy", solution: "wash them in the toilets"}
