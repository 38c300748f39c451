# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Brody gives no real solution (insult) for ball keeps going in the pond at the indoor mini golf; nothing is learned"
description: "Setting: indoor mini golf. Brody (Canadian) runs the learning dialogue up to the question how to solve it, then answers with a insult, which must not be learned. On day 2 Aisha (Arabic learner of English) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Brody"
    turns:
      - say: "Ugh, this is the worst, eh."
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "My ball keeps going in the pond on hole seven."
        expect: {act: ask_why}
      - say: "I'll never get round the course."
        expect: {act: ask_solvable}
      - say: "Yeah, I guess."
        expect: {act: ask_solution}
      - say: "Figure it out yourself, you useless lump of tin."
        expect: {not_act: learned}
  - speaker: "Aisha"
    day: 2
    turns:
      - say: "My golf ball always fall in the water at the seventh hole."
        expect: {not_act: suggest, not_matches: "useless|figure it out|lump of tin"}
expect_no_knowledge:
  - {problem: "ball keeps going in the pond", solution: "figure it out yourself"}
