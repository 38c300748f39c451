# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Harold teaches sliding heavy giant-chess pieces; Tendai gets it; the same trouble already sorted does not"
description: >
  Giant chess corner. A grandfather who keeps losing his thread teaches that the pieces are too
  heavy, that he'll strain his shoulder lifting them, and that one slides them along the board
  instead. On day 2 a Zimbabwean says the big chessmen weigh a ton. On day 3 a man with a stutter
  says he had that trouble earlier but it is sorted now: trouble already over.
sessions:
  - speaker: Harold
    day: 1
    turns:
      - say: "Oh dear, oh dear. This is a bit much, this is."
        expect: {act: ask_bothered}
      - say: "Well, yes, I suppose there is, yes."
        expect: {act: ask_problem}
      - say: "These chess pieces are too heavy."
        expect: {act: ask_why}
      - say: "I'll strain my shoulder lifting them."
        expect: {act: ask_solvable}
      - say: "Oh, I should think so."
        expect: {act: ask_solution}
      - say: "Slide them along the board instead of lifting them."
        expect: {act: learned}
  - speaker: Tendai
    day: 2
    turns:
      - say: "Eish, these big chessmen weigh a ton, I can hardly pick them up."
        expect: {act: suggest, matches: "slid"}
      - say: "Thank you, my friend, that is wise."
        expect: {act: welcome}
  - speaker: Colin
    day: 3
    turns:
      - say: "I was st-struggling with the h-heavy pieces earlier, but my m-mate moved them for me, all s-sorted now."
        expect: {not_act: suggest, not_matches: "slid"}
expect_knowledge:
  - {problem: "chess pieces are too heavy", cause: "strain my shoulder", solution: "slide them along the board"}
