# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Mobility scooter hire: a formal elderly gentleman teaches about a low battery; a Somali visitor benefits"
description: >
  Setting: mobility scooter hire. Day 1 Mr Pemberton (very formal elderly gentleman) teaches: the battery of his hired
  scooter is running low -> he shall be stranded at the far end of the centre -> swap it for a charged one at the
  hire desk. Day 2 Hodan (Somali) says her scooter is nearly out of power. Day 3 Declan (Dublin) says the battery
  is grand, it's the basket that's broken: negated trouble plus a different problem.
sessions:
  - speaker: "Mr Pemberton"
    day: 1
    turns:
      - say: "I must say, this is most vexing."
        expect: {act: "ask_bothered"}
      - say: "Indeed it is, yes."
        expect: {act: "ask_problem"}
      - say: "The battery on my hired scooter is running low."
        expect: {act: "ask_why"}
      - say: "I shall be stranded at the far end of the centre."
        expect: {act: "ask_solvable"}
      - say: "I believe so, yes."
        expect: {act: "ask_solution"}
      - say: "Swap it for a charged one at the hire desk."
        expect: {act: "learned"}
  - speaker: "Hodan"
    day: 2
    turns:
      - say: "Walaal, my scooter is nearly out of power, the light is red."
        expect: {act: "suggest", matches: "swap"}
      - say: "Mahadsanid, thank you."
        expect: {act: "welcome"}
  - speaker: "Declan"
    day: 3
    turns:
      - say: "The battery on this scooter is grand, it's the basket that's broke."
        expect: {not_act: "suggest", not_matches: "swap"}
expect_knowledge:
  - {problem: "scooter battery running low", cause: "be stranded", solution: "swap it for a charged one"}
