# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Currency desk: an Egyptian visitor teaches about coins the desk refuses; a Boston American benefits"
description: >
  Setting: currency exchange desk. Day 1 Karim (Egyptian) teaches: the exchange desk won't take his coins ->
  he will be stuck with coins he cannot spend -> put them in the charity box by the desk. Day 2 Kevin
  (Boston) says the guy there doesn't buy back coins. Day 3 Andrei (Romanian) has a torn note the desk
  refuses: near miss, a different problem.
sessions:
  - speaker: "Karim"
    day: 1
    turns:
      - say: "Yani, honestly, this is so annoying."
        expect: {act: "ask_bothered"}
      - say: "Yes habibi, very much."
        expect: {act: "ask_problem"}
      - say: "The exchange desk won't take my coins."
        expect: {act: "ask_why"}
      - say: "I will be stuck with coins I cannot spend."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think so."
        expect: {act: "ask_solution"}
      - say: "Put them in the charity box by the desk."
        expect: {act: "learned"}
  - speaker: "Kevin"
    day: 2
    turns:
      - say: "The currency exchange guy says they don't buy back coins, only bills. Wicked annoying."
        expect: {act: "suggest", matches: "charity box"}
      - say: "Cheers pal, appreciate it."
        expect: {act: "welcome"}
  - speaker: "Andrei"
    day: 3
    turns:
      - say: "The exchange desk will not take my twenty euro note because it is torn."
        expect: {not_act: "suggest", not_matches: "charity box"}
expect_knowledge:
  - {problem: "exchange desk won't take my coins", cause: "stuck with coins I cannot spend", solution: "put them in the charity box"}
