# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Mathieu teaches about baffling game rules, Hauwa benefits"
description: "Board game café. A Québécois speaker teaches; a Hausa speaker says nobody at the table can follow the instruction booklet; a London teenager finds the dice are missing (a different trouble)."
sessions:
  - speaker: "Mathieu"
    day: 1
    turns:
      - say: "Tabarnak, this night is going nowhere."
        expect: {act: "ask_bothered"}
      - say: "Oui, yes."
        expect: {act: "ask_problem"}
      - say: "We can't understand the rules of this game."
        expect: {act: "ask_why"}
      - say: "We will argue all night and nobody has fun."
        expect: {act: "ask_solvable"}
      - say: "Yeah, sure."
        expect: {act: "ask_solution"}
      - say: "Watch a how-to-play video on your phone."
        expect: {act: "learned"}
  - speaker: "Hauwa"
    day: 2
    turns:
      - say: "Please, none of us can follow this instruction booklet for the game, it is too confusing."
        expect: {act: "suggest", matches: "video"}
      - say: "Na gode, thank you."
        expect: {act: "welcome"}
  - speaker: "Jaden"
    day: 3
    turns:
      - say: "Allow it, someone's nicked the dice out this game, we can't even start."
        expect: {not_act: "suggest", not_matches: "video"}
expect_knowledge:
  - {problem: "can't understand the rules of this game", cause: "argue all night", solution: "watch a how-to-play video"}
