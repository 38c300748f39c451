# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Wanjiru at the photo booth teaches about swallowed coins; Ioana benefits; a refunded booth is left alone"
description: >
  Wanjiru (Kenyan English) teaches that a photo booth eating her coins means no passport photos
  today, and that paying by card instead of coins solves it. Next day Ioana (Romanian learner of
  English) says the machine swallows her money and must be told to pay by card. On day 3 Ravi's coins
  were eaten yesterday but refunded: the trouble is over, so nothing may be suggested.
sessions:
  - speaker: Wanjiru
    day: 1
    turns:
      - say: "Aiee, this machine, I am telling you."
        expect: {act: ask_bothered}
      - say: "Yes, very much."
        expect: {act: ask_problem}
      - say: "The photo booth keeps eating my coins."
        expect: {act: ask_why}
      - say: "I will not get my passport photos today."
        expect: {act: ask_solvable}
      - say: "Yes, surely."
        expect: {act: ask_solution}
      - say: "By paying with a card instead of coins."
        expect: {act: learned}
  - speaker: Ioana
    day: 2
    turns:
      - say: "This photo machine is swallowing my money and is giving me nothing."
        expect: {act: suggest, matches: "card"}
      - say: "Thank you, you are very kind."
        expect: {act: welcome}
  - speaker: Ravi
    day: 3
    turns:
      - say: "The photo booth ate my coins yesterday, but they gave me a refund, so it's all sorted."
        expect: {not_act: suggest, not_matches: "card"}
expect_knowledge:
  - {problem: "photo booth keeps eating my coins", cause: "not get my passport photos", solution: "pay with a card instead of coins"}
