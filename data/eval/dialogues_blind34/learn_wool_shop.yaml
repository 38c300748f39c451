# Suite blind34 / learn_wool_shop
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 wool shop: Morwenna teaches a bowl for tangling wool, Ayodele benefits, Gary has untangled his"
description: "Setting: the wool and craft shop. Teacher: a Cornish pensioner. Day 2: a Yoruba speaker. Day 3: a voice-to-text user whose knot is already sorted."
sessions:
  - speaker: "Morwenna"
    day: 1
    turns:
      - say: "Dear oh dear, my 'ansum."
        expect: {act: "ask_bothered"}
      - say: "Well yes, there is, now you mention it."
        expect: {act: "ask_problem"}
      - say: "My knitting keeps getting tangled."
        expect: {act: "ask_why"}
      - say: "I drop my stitches and the scarf goes all holey."
        expect: {act: "ask_solvable"}
      - say: "Oh I should think so."
        expect: {act: "ask_solution"}
      - say: "Keep the ball of wool in a bowl beside you."
        expect: {act: "learned"}
  - speaker: "Ayodele"
    day: 2
    turns:
      - say: "This yarn is always knotting itself every time I pull it"
        expect: {act: "suggest", matches: "bowl"}
      - say: "Thank you very much, God bless you."
        expect: {act: "welcome"}
  - speaker: "Gary"
    day: 3
    turns:
      - say: "i sorted out the knot in my wool its all fine now"
        expect: {not_act: "suggest", not_matches: "bowl"}
expect_knowledge:
  - {problem: "knitting keeps getting tangled", cause: "drop my stitches", solution: "keep the ball of wool in a bowl"}
