# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Olena teaches that a dead terrace heater calls for a blanket; Darlene benefits"
description: >
  Rooftop terrace bar in winter. Day 1 Olena, a Ukrainian learner of English, teaches:
  the heater over the table is not working; they will freeze; ask the bar staff for a blanket.
  Day 2 Darlene (American Southern) says the heater is plumb dead and must be told about the blanket.
  Day 3 Ciaran (Northern Irish) has a heater that works too well: no blanket suggestion.
sessions:
  - speaker: "Olena"
    day: 1
    turns:
      - say: "Oh, this is terrible, really terrible."
        expect: {act: "ask_bothered"}
      - say: "Yes, very much."
        expect: {act: "ask_problem"}
      - say: "The heater over our table is not working."
        expect: {act: "ask_why"}
      - say: "We will freeze sitting out here."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think so."
        expect: {act: "ask_solution"}
      - say: "Ask the bar staff for a blanket."
        expect: {act: "learned"}
  - speaker: "Darlene"
    day: 2
    turns:
      - say: "Hon, that patio heater by the railing is plumb dead."
        expect: {act: "suggest", matches: "blanket"}
      - say: "Well ain't you sweet, thank you kindly."
        expect: {act: "welcome"}
  - speaker: "Ciaran"
    day: 3
    turns:
      - say: "The heater over this table's working far too well, I'm roasting under it."
        expect: {not_act: "suggest", not_matches: "blanket"}
expect_knowledge:
  - {problem: "heater not working", cause: "freeze", solution: "ask the bar staff for a blanket"}
