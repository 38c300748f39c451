# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Art supplies shop: a non-answer is no solution"
description: >
  Setting: art supplies shop. Day 1 Joseph (Ugandan) says his watercolour paints have dried out in the tin and he
  cannot finish his painting, agrees it can be solved, then does not know how. Day 2 Nerys (Welsh valleys
  grandmother) has paints gone hard and cracked and must get no suggestion.
sessions:
  - speaker: "Joseph"
    day: 1
    turns:
      - say: "Eh, this thing is annoying me."
        expect: {act: "ask_bothered"}
      - say: "Yes, somehow."
        expect: {act: "ask_problem"}
      - say: "My watercolour paints have dried out in the tin."
        expect: {act: "ask_why"}
      - say: "I cannot finish my painting for my niece."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think it can."
        expect: {act: "ask_solution"}
      - say: "Hmm, I'm not really sure, maybe, who knows."
        expect: {not_act: "learned"}
  - speaker: "Nerys"
    day: 2
    turns:
      - say: "Duw, my little paints have all gone hard and cracked in the box, love."
        expect: {not_act: "suggest", not_matches: "not really sure|who knows"}
expect_no_knowledge:
  - {problem: "watercolour paints dried out", solution: "not sure"}
