# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Martin, who stutters, teaches thinner for thick model paint; Dewi gets it; spilled paint does not"
description: >
  Model kit and hobby shop. A man with a stutter teaches that his paint has gone thick, that it
  leaves brush marks, and that one adds a few drops of thinner. On day 2 an Indonesian says her
  model paint is all gloopy, like glue. On day 3 a chef on a break has knocked a pot of paint all
  over the kit box, a near miss.
sessions:
  - speaker: Martin
    day: 1
    turns:
      - say: "Oh, th-th-this is so annoying."
        expect: {act: ask_bothered}
      - say: "Y-yes, there is."
        expect: {act: ask_problem}
      - say: "My p-paint has gone thick."
        expect: {act: ask_why}
      - say: "It l-leaves brush marks."
        expect: {act: ask_solvable}
      - say: "Y-yes."
        expect: {act: ask_solution}
      - say: "Add a f-few drops of thinner."
        expect: {act: learned}
  - speaker: Dewi
    day: 2
    turns:
      - say: "My model paint is all gloopy now, like glue, aduh."
        expect: {act: suggest, matches: "thinner"}
      - say: "Terima kasih, thank you."
        expect: {act: welcome}
  - speaker: Ricky
    day: 3
    turns:
      - say: "I've knocked a whole pot of paint over the kit box, what a mess."
        expect: {not_act: suggest, not_matches: "thinner"}
expect_knowledge:
  - {problem: "paint has gone thick", cause: "leaves brush marks", solution: "add a few drops of thinner"}
