# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Jeroen teaches that a mattress sunk in the middle wants turning every month; Padraig benefits"
description: "Bed and mattress showroom. A Flemish speaker teaches; a Kerry farmer and his wife slide into a hollow in their bed; a Lao speaker's too-hard mattress is a different trouble."
sessions:
  - speaker: "Jeroen"
    day: 1
    turns:
      - say: "Pff, it is not going so well, he."
        expect: {act: ask_bothered}
      - say: "Ja, yes, there is something."
        expect: {act: ask_problem}
      - say: "Our mattress has sunk in the middle."
        expect: {act: ask_why}
      - say: "My wife and I roll into the hole and we do not sleep."
        expect: {act: ask_solvable}
      - say: "Yes, I think it is possible."
        expect: {act: ask_solution}
      - say: "Turn the mattress around every month, head to foot."
        expect: {act: learned}
  - speaker: "Padraig"
    day: 2
    turns:
      - say: "There's a big hollow in the middle of our bed, the two of us do be slidin into it all night."
        expect: {act: suggest, matches: "turn"}
      - say: "God bless you, thanks."
        expect: {act: welcome}
  - speaker: "Khamla"
    day: 3
    turns:
      - say: "This mattress is too hard for me, my hip is sore when I lie on it."
        expect: {not_act: suggest, not_matches: "turn"}
expect_knowledge:
  - {problem: "mattress has sunk in the middle", cause: "roll into the hole and not sleep", solution: "turn the mattress every month"}
