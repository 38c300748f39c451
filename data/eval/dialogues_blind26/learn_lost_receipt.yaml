# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Shannon teaches showing the bank statement for a lost receipt; Gladys gets it; a receipt in hand does not"
description: >
  Gift exchange desk on Christmas evening. A Liverpudlian teaches that having lost the receipt
  for her present means they won't let her swap it, and that one shows them the bank statement
  on the phone. On day 2 a Peruvian says she no longer has the ticket from the till for her
  present. On day 3 a Minnesotan has her receipt right there but the sweater is the wrong colour.
sessions:
  - speaker: Shannon
    day: 1
    turns:
      - say: "Oh, this is a nightmare, this is."
        expect: {act: ask_bothered}
      - say: "Yeah, there is, love."
        expect: {act: ask_problem}
      - say: "I've lost the receipt for my present."
        expect: {act: ask_why}
      - say: "They won't let me swap it."
        expect: {act: ask_solvable}
      - say: "Yeah, I think so."
        expect: {act: ask_solution}
      - say: "Show them the bank statement on your phone."
        expect: {act: learned}
  - speaker: Gladys
    day: 2
    turns:
      - say: "I don't have the ticket from the till for this present anymore, I threw it away."
        expect: {act: suggest, matches: "statement"}
      - say: "Muchas gracias, thank you, feliz Navidad."
        expect: {act: welcome}
  - speaker: Darlene
    day: 3
    turns:
      - say: "I've got my receipt right here, but the sweater's the wrong color, ya know."
        expect: {not_act: suggest, not_matches: "statement"}
expect_knowledge:
  - {problem: "lost the receipt", cause: "won't let me swap it", solution: "show them the bank statement"}
