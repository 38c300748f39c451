# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Sushi conveyor bar: a Vietnamese diner teaches about the belt going too fast; a Boston American benefits"
description: >
  Setting: sushi conveyor bar. Day 1 Minh (Vietnamese) teaches: the plates on the belt go past too fast -> he
  cannot grab the sushi he wants -> order straight from the chef on the tablet. Day 2 Maureen (Boston) says the
  sushi is zipping by way too quick. Day 3 Haruto (Japanese) says the belt has stopped: near miss.
sessions:
  - speaker: "Minh"
    day: 1
    turns:
      - say: "Ôi trời, so annoying, this one."
        expect: {act: "ask_bothered"}
      - say: "Yes, a little bit, yes."
        expect: {act: "ask_problem"}
      - say: "The plates on the belt go past too fast."
        expect: {act: "ask_why"}
      - say: "I cannot grab the sushi I want."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think can."
        expect: {act: "ask_solution"}
      - say: "Order straight from the chef on the tablet."
        expect: {act: "learned"}
  - speaker: "Maureen"
    day: 2
    turns:
      - say: "The sushi's zipping by way too quick on that conveyor."
        expect: {act: "suggest", matches: "tablet"}
      - say: "Oh, thanks a bunch, hon."
        expect: {act: "welcome"}
  - speaker: "Haruto"
    day: 3
    turns:
      - say: "Excuse me, the conveyor belt has stopped, no sushi is coming round."
        expect: {not_act: "suggest", not_matches: "tablet"}
expect_knowledge:
  - {problem: "plates on the belt go past too fast", cause: "cannot grab the sushi", solution: "order from the chef on the tablet"}
