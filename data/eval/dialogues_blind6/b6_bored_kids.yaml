name: Lisa's kids are bored, Craig gets the soft-play tip; Fiona's hungry kids do not
description: Blind set 6. Children in the mall; the near miss is another children's need.
sessions:
  - speaker: Lisa
    turns:
      - say: "The kids are bored out of their minds and they're driving me mad"
        expect: {act: ask_why}
      - say: "I can't get any of my shopping done with them whining"
        expect: {act: ask_solvable}
      - say: "definitely"
        expect: {act: ask_solution}
      - say: "take them to the soft play on level two, they'll run about for an hour"
        expect: {act: learned}
  - speaker: Craig
    day: 2
    turns:
      - say: "my children are so bored, they keep moaning at me"
        expect: {act: suggest, matches: "soft play"}
  - speaker: Fiona
    day: 2
    turns:
      - say: "the kids are starving, they want their tea"
        expect: {not_act: suggest, not_matches: "soft play"}
