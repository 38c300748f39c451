# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Len teaches waterproofing spray for a leaky tent, Martina benefits
description: >
  Camping and outdoor shop. Day 1 a Norfolk farmer teaches that his tent leaks like a sieve,
  so all his bedding gets soaked, and that you spray it with waterproofing spray. Day 2 an
  Argentine speaker says water comes into her tent when it rains. Day 3 a shy customer's
  tent leaked last summer but they have a new one: trouble over, long ago.
sessions:
  - speaker: Len
    day: 1
    turns:
      - say: "Blast, that's a rum ol' job, that is."
        expect: {act: ask_bothered}
      - say: "That it is, yes."
        expect: {act: ask_problem}
      - say: "My tent leak like a sieve."
        expect: {act: ask_why}
      - say: "All my bedding get soaked."
        expect: {act: ask_solvable}
      - say: "Yes, I reckon so."
        expect: {act: ask_solution}
      - say: "Spray it with waterproofing spray."
        expect: {act: learned}
  - speaker: Martina
    day: 2
    turns:
      - say: "Water is coming inside my tent every time it rains, che."
        expect: {act: suggest, matches: "waterproof"}
      - say: "Gracias, genial, thank you."
        expect: {act: welcome}
  - speaker: Paul
    day: 3
    turns:
      - say: "Our tent leaked all last summer, um, but we got a new one, so it's fine now."
        expect: {not_act: suggest, not_matches: "waterproof"}
expect_knowledge:
  - {problem: "my tent leaks", cause: "bedding gets soaked", solution: "spray it with waterproofing spray"}
