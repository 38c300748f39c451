# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Dawn (Brummie) teaches a padded liner for a loose kart helmet; Yuki benefits"
description: "Setting: go-kart track. Day 1 Dawn (Brummie) teaches the problem, its cause and a solution; day 2 Yuki (Japanese learner) says the same problem in other words and must be offered the solution; day 3 Terry (Geordie) says something alike (near miss: helmet too small, not too big) and must not be offered it."
sessions:
  - speaker: "Dawn"
    day: 1
    turns:
      - say: "Ar, it's doin me head in, bab, honestly."
        expect: {act: ask_bothered}
      - say: "Ar, summat is, yeah."
        expect: {act: ask_problem}
      - say: "The helmet's too big for me, it wobbles all over me head."
        expect: {act: ask_why}
      - say: "It'll slip down over me eyes on the bends."
        expect: {act: ask_solvable}
      - say: "Yeah, course it is."
        expect: {act: ask_solution}
      - say: "Ask the marshal for one of them padded liners to go under it."
        expect: {act: learned}
  - speaker: "Yuki"
    day: 2
    turns:
      - say: "Excuse me, this helmet is very loose, it moves around on my head when I turn."
        expect: {act: suggest, matches: "liner"}
      - say: "Ah, thank you very much!"
        expect: {act: welcome}
  - speaker: "Terry"
    day: 3
    turns:
      - say: "This helmet's ower small, man, I cannit get it past me ears."
        expect: {not_act: suggest, not_matches: "liner"}
expect_knowledge:
  - {problem: "helmet too big", cause: "slip over my eyes", solution: "ask the marshal for a padded liner"}
