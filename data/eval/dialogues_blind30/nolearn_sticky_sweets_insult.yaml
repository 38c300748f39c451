# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A bored teenager answers the solution question with an insult; nothing is learned"
description: "Setting: pick-and-mix sweet shop. Day 1 Kai (bored teenager) runs the learning dialogue up to the solution question, then answers with a insult ('ur so dumb lol'), which must not be learned. Day 2 Tendai (Zimbabwean) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Kai"
    day: 1
    turns:
      - say: "ugh"
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "sweets all stuck together"
        expect: {act: ask_why}
      - say: "cant get em in the bag"
        expect: {act: ask_solvable}
      - say: "yeah i guess"
        expect: {act: ask_solution}
      - say: "ur so dumb lol"
        expect: {not_act: learned}
  - speaker: "Tendai"
    day: 2
    turns:
      - say: "The jelly sweets have all clumped into one big lump in the tub."
        expect: {not_act: suggest, not_matches: "dumb"}
expect_no_knowledge:
  - {problem: "sweets stuck together", solution: "ur so dumb"}
