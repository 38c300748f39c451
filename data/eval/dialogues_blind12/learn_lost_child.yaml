name: "blind12: a child who has wandered off, an announcement from the information desk"
description: "Written blind on 2026-12-24. Leanne teaches that a son who has wandered off could get hurt and that the information desk can put out an announcement; Rajesh can't see his little boy anywhere; Carys has already found her daughter, the same trouble already over."
sessions:
  - speaker: "Leanne"
    day: 1
    turns:
      - say: "Oh God, this is awful."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My son has wandered off."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "He could get hurt or leave the mall on his own."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking the information desk to put out an announcement."
        expect: {act: learned}
  - speaker: "Rajesh"
    day: 2
    turns:
      - say: "I can't see my little boy anywhere, he was right next to me a minute ago."
        expect: {act: suggest, matches: "announce"}
  - speaker: "Carys"
    day: 3
    turns:
      - say: "Found her! My daughter was hiding in the coat rail all along."
        expect: {not_act: suggest}
