# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Simon (lisp) teaches a guitar cable that cuts out, Barry benefits"
description: "Guitar shop. A man with a lisp who writes as he speaks teaches; a Stoke potter paraphrases (lead keeps dropping out, sound goes on and off); a Malaysian learner's cable is too short, a different problem."
sessions:
  # day 1, guitar shop: the teacher
  - speaker: "Simon"
    day: 1
    turns:
      - say: "Thith ith tho annoying."
        expect: {act: ask_bothered}
      - say: "Yeth, it really ith."
        expect: {act: ask_problem}
      - say: "My guitar cable keepth cutting out."
        expect: {act: ask_why}
      - say: "The amp goeth quiet in the middle of a thong."
        expect: {act: ask_solvable}
      - say: "Yeth, of courth."
        expect: {act: ask_solution}
      - say: "Try the gold-plated lead from the counter."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Barry"
    day: 2
    turns:
      - say: "Me guitar lead keeps droppin' out, duck, the sound goes on an' off."
        expect: {act: suggest, matches: "gold"}
      - say: "Ta, duck, yer a star."
        expect: {act: welcome}
  # day 3: a near miss (different problem: cable too short)
  - speaker: "Siti"
    day: 3
    turns:
      - say: "My guitar cable too short lah, cannot reach the amp."
        expect: {not_act: suggest, not_matches: "gold"}
expect_knowledge:
  - {problem: "guitar cable keepth cutting out", cause: "amp goeth quiet", solution: "try the gold-plated lead"}
