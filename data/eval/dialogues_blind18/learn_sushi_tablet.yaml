# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Omar at the sushi conveyor teaches about plates going too fast; Tyler benefits; praise for a fast chef is left alone"
description: >
  Omar (Arabic speaker, learner of English) teaches that plates going too fast on the belt leave him
  hungry, and that ordering from the tablet on the table solves it. Next day teenager Tyler texts that
  the sushi keeps zooming past and must be told about the tablet. On day 3 Grace admires how fast the
  chef is: praise, not a problem.
sessions:
  - speaker: Omar
    day: 1
    turns:
      - say: "Wallah, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes, yes."
        expect: {act: ask_problem}
      - say: "The plates go too fast on the belt, I cannot catch them."
        expect: {act: ask_why}
      - say: "I will stay hungry."
        expect: {act: ask_solvable}
      - say: "Yes, of course."
        expect: {act: ask_solution}
      - say: "Order from the tablet on the table."
        expect: {act: learned}
  - speaker: Tyler
    day: 2
    turns:
      - say: "the sushi keeps zooming past before i can grab any lol"
        expect: {act: suggest, matches: "tablet"}
      - say: "thanks bro"
        expect: {act: welcome}
  - speaker: Grace
    day: 3
    turns:
      - say: "The chef is so fast with that knife, it's amazing to watch!"
        expect: {not_act: suggest, not_matches: "tablet"}
expect_knowledge:
  - {problem: "plates go too fast on the belt", cause: "stay hungry", solution: "order from the tablet on the table"}
