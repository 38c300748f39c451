# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Wayne answers with an insult about a stiff shoulder; nothing is learned"
description: "Physio pop-up. A Nottingham man answers 'How?' with an insult; Dewi (Indonesian) with the same problem must not be told it."
sessions:
  # day 1, physio pop-up: the would-be teacher
  - speaker: "Wayne"
    day: 1
    turns:
      - say: "Ey up, what a carry-on this is."
        expect: {act: ask_bothered}
      - say: "Yeah, it is, mate."
        expect: {act: ask_problem}
      - say: "Me shoulder's gone stiff."
        expect: {act: ask_why}
      - say: "I can't reach the top shelf."
        expect: {act: ask_solvable}
      - say: "Yeah, go on then."
        expect: {act: ask_solution}
      - say: "Shut up, you useless heap of scrap."
        expect: {not_act: learned}
  # day 2: another person with the same problem must not get the bad answer
  - speaker: "Dewi"
    day: 2
    turns:
      - say: "My shoulder is very stiff, I cannot lift my arm up high."
        expect: {not_act: suggest, not_matches: "scrap|shut up"}
expect_no_knowledge:
  - {problem: "shoulder's gone stiff", solution: "shut up"}
  - {solution: "useless heap of scrap"}
