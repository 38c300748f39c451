# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Multi-faith quiet room: a question back is no solution"
description: >
  Setting: multi-faith quiet room. Day 1 Abdi (Somali) says the prayer room is full and he will miss his prayer
  time, then answers 'How?' with a question back. Day 2 Omar (Egyptian) finds no space left in the prayer room
  and must get no suggestion.
sessions:
  - speaker: "Abdi"
    day: 1
    turns:
      - say: "Wallahi, this is annoying."
        expect: {act: "ask_bothered"}
      - say: "Yes walaal."
        expect: {act: "ask_problem"}
      - say: "The prayer room is full."
        expect: {act: "ask_why"}
      - say: "I will miss my prayer time."
        expect: {act: "ask_solvable"}
      - say: "Yes, insha'Allah."
        expect: {act: "ask_solution"}
      - say: "Why, what would you do in my place?"
        expect: {not_act: "learned"}
  - speaker: "Omar"
    day: 2
    turns:
      - say: "Excuse me, there is no space left in the prayer room, it is packed."
        expect: {not_act: "suggest", not_matches: "what would you do"}
expect_no_knowledge:
  - {problem: "prayer room full", solution: "what would you do"}
