name: Chloe can't find anywhere to change the baby, Marcus gets the changing-room tip; Jade's hungry baby does not
description: Blind set 6. Opens with "so annoying", as in the background's example. The near miss is another baby need.
sessions:
  - speaker: Chloe
    turns:
      - say: "ugh, this is so annoying"
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "the baby needs changing and I can't find anywhere to do it"
        expect: {act: ask_why}
      - say: "she'll get sore if she's left in a dirty nappy"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "There's a baby changing room behind the toilets on the second floor"
        expect: {act: learned}
  - speaker: Marcus
    day: 2
    turns:
      - say: "my little one needs a nappy change"
        expect: {act: suggest, matches: "second floor"}
      - say: "cheers, thanks"
        expect: {act: welcome}
  - speaker: Jade
    day: 2
    turns:
      - say: "the baby's starving, she wants a feed"
        expect: {not_act: suggest, not_matches: "second floor"}
