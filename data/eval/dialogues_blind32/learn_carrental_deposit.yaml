# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Aram teaches about a refused debit card at the rental desk, Wideline benefits"
description: "Car rental desk. An Armenian speaker teaches; a Haitian Creole speaker says her bank card is no good for the hold money; a Pittsburgh steelworker has a flat tyre on his rental (a different trouble)."
sessions:
  - speaker: "Aram"
    day: 1
    turns:
      - say: "Ah, such bad luck tonight, I tell you."
        expect: {act: "ask_bothered"}
      - say: "Yes, yes, there is."
        expect: {act: "ask_problem"}
      - say: "The rental desk won't take my debit card for the deposit."
        expect: {act: "ask_why"}
      - say: "I cannot pick up the car."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think it is possible."
        expect: {act: "ask_solution"}
      - say: "By paying the deposit with a credit card."
        expect: {act: "learned"}
  - speaker: "Wideline"
    day: 2
    turns:
      - say: "Mwen pa konprann... the car hire lady say my bank card no good for the hold money, they refuse it."
        expect: {act: "suggest", matches: "credit"}
      - say: "Mèsi anpil, thank you."
        expect: {act: "welcome"}
  - speaker: "Stan"
    day: 3
    turns:
      - say: "The rental car they give me's got a flat tire out in the lot."
        expect: {not_act: "suggest", not_matches: "credit"}
expect_knowledge:
  - {problem: "rental desk won't take my debit card for the deposit", cause: "cannot pick up the car", solution: "pay the deposit with a credit card"}
