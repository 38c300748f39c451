# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Chloe at the nail bar teaches about a chipped nail; Jade benefits; a chipped mug is a different problem"
description: >
  Chloe (Essex) teaches that a chipped nail snags on everything and should be filed smooth with an
  emery board. Next day teenager Jade texts the same trouble in her own way and must be told to file
  it. On day 3 Mr Patel has chipped his favourite mug: a different problem, so no nail advice.
sessions:
  - speaker: Chloe
    day: 1
    turns:
      - say: "Honestly, that's just typical, innit."
        expect: {act: ask_bothered}
      - say: "Yeah, it is actually."
        expect: {act: ask_problem}
      - say: "I've chipped my nail."
        expect: {act: ask_why}
      - say: "It'll snag on everything."
        expect: {act: ask_solvable}
      - say: "Course it is."
        expect: {act: ask_solution}
      - say: "File it smooth with an emery board."
        expect: {act: learned}
  - speaker: Jade
    day: 2
    turns:
      - say: "omg ive chipped a nail n its all jaggedy"
        expect: {act: suggest, matches: "file"}
      - say: "aw thanks"
        expect: {act: welcome}
  - speaker: Mr Patel
    day: 3
    turns:
      - say: "I've chipped my favourite mug, the one my daughter gave me."
        expect: {not_act: suggest, not_matches: "file"}
expect_knowledge:
  - {problem: "chipped my nail", cause: "snag on everything", solution: "file it smooth with an emery board"}
