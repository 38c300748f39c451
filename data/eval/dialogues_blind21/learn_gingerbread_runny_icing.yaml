# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Ka-ming teaches about icing is too runny at the gingerbread house workshop, Priya benefits"
description: "Setting: gingerbread house workshop. Teacher Ka-ming (Hong Kong English) on day 1; Priya (nervous first-time visitor) states the same problem in other words on day 2; Mrs Okafor (pregnant woman) on day 3 is a near miss: the opposite icing trouble (too hard)."
sessions:
  - speaker: "Ka-ming"
    turns:
      - say: "Aiya, so frustrating lah."
        expect: {act: ask_bothered}
      - say: "Yes lah, something."
        expect: {act: ask_problem}
      - say: "The icing is too runny."
        expect: {act: ask_why}
      - say: "The roof of my gingerbread house keeps sliding off."
        expect: {act: ask_solvable}
      - say: "Yes, should be can."
        expect: {act: ask_solution}
      - say: "Add more icing sugar to make it thick."
        expect: {act: learned}
  - speaker: "Priya"
    day: 2
    turns:
      - say: "Um, sorry, my icing's gone all watery, is that normal?"
        expect: {act: suggest, matches: "icing sugar"}
      - say: "Oh, thank you, that's really kind."
        expect: {act: welcome}
  - speaker: "Mrs Okafor"
    day: 3
    turns:
      - say: "The icing's gone rock hard in the bag and I can't squeeze any out."
        expect: {not_act: suggest, not_matches: "icing sugar"}
expect_knowledge:
  - {problem: "icing is too runny", cause: "roof keeps sliding off", solution: "add more icing sugar"}
