name: Claire's son has wandered off, Omar who can't find his little girl gets the security desk; Fiona who found hers gets nothing
description: Blind set 5. A lost child; the near miss is a child found again.
sessions:
  - speaker: Claire
    turns:
      - say: "My son's wandered off, I can't see him anywhere"
        expect: {act: ask_why}
      - say: "he's only five, he could get hurt or go outside"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "Go to the security desk by the main entrance, they'll put out an announcement"
        expect: {act: learned}
  - speaker: Omar
    day: 2
    turns:
      - say: "I can't find my little girl, she was right here a minute ago"
        expect: {act: suggest, matches: "security"}
  - speaker: Fiona
    day: 2
    turns:
      - say: "Lost my daughter for a sec but she was just hiding behind the coats lol"
        expect: {not_act: suggest, not_matches: "security"}
