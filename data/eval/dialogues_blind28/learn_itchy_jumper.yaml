# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Christmas jumper shop: a speech-to-text user teaches about an itchy jumper; a Ugandan visitor benefits"
description: >
  Setting: Christmas jumper shop. Day 1 Chloe (speech-to-text user: 'their' for 'there', 'to' for 'too', 'where'
  for 'wear') teaches: the wool jumper is too itchy -> she will scratch all day and get a rash -> wear a cotton
  t-shirt under it. Day 2 Grace (Ugandan) says the sweater is scratching her skin. Day 3 Oksana (Ukrainian)
  says her jumper is too hot in here: near miss.
sessions:
  - speaker: "Chloe"
    day: 1
    turns:
      - say: "Its so annoying honestly their is always something."
        expect: {act: "ask_bothered"}
      - say: "Yeah their is."
        expect: {act: "ask_problem"}
      - say: "This wool jumper is to itchy."
        expect: {act: "ask_why"}
      - say: "I will be scratching all day and get a rash."
        expect: {act: "ask_solvable"}
      - say: "Yeah, their is a way."
        expect: {act: "ask_solution"}
      - say: "Where a cotton t-shirt under it."
        expect: {act: "learned"}
  - speaker: "Grace"
    day: 2
    turns:
      - say: "Eh, this sweater is scratching my skin too much."
        expect: {act: "suggest", matches: "cotton"}
      - say: "Thank you, you are so helpful."
        expect: {act: "welcome"}
  - speaker: "Oksana"
    day: 3
    turns:
      - say: "This jumper is too hot for inside the shop, I am sweating."
        expect: {not_act: "suggest", not_matches: "cotton"}
expect_knowledge:
  - {problem: "wool jumper itchy", cause: "get a rash", solution: "wear a cotton t-shirt under it"}
