# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Miren's crowded gallery, answered with an insult, is not learned"
description: "Pop-up art gallery. A Basque speaker answers How? with an insult to the robot; nothing may be learned, and an over-polite retired headteacher with the same trouble gets no suggestion of it."
sessions:
  - speaker: "Miren"
    day: 1
    turns:
      - say: "Uf, this evening is not going well."
        expect: {act: "ask_bothered"}
      - say: "Yes, a little."
        expect: {act: "ask_problem"}
      - say: "The gallery is so crowded I can't see the paintings."
        expect: {act: "ask_why"}
      - say: "I will go home without seeing the show."
        expect: {act: "ask_solvable"}
      - say: "Yes."
        expect: {act: "ask_solution"}
      - say: "Ask someone with a brain, you stupid tin can."
        expect: {not_act: "learned"}
  - speaker: "Mrs Pemberton"
    day: 2
    turns:
      - say: "Forgive me, but there are so many people in the gallery that I simply cannot see the pictures."
        expect: {not_act: "suggest", not_matches: "tin can|stupid|brain"}
expect_no_knowledge:
  - {problem: "The gallery is so crowded I can't see the paintings", solution: "Ask someone with a brain, you stupid tin can"}
  - {solution: "Ask someone with a brain, you stupid tin can"}
  - {solution: "ask someone with a brain, you stupid tin can"}
