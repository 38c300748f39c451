name: "Kids' play area on a rainy Saturday: bored children and the soft play"
description: >-
  Blind9 learning suite. Gemma teaches problem, cause and solution on day 1 in the order of
  the background's example; Darren states the same problem in other words on day 2 and must get
  the suggestion; Aisha has a near miss on day 3 and must not.
sessions:
  - speaker: Gemma
    day: 1
    turns:
      - say: "honestly, it's so annoying"
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The kids are bored."
        expect: {act: ask_why}
      - say: "they end up fighting with each other"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "Take them to the soft play on the top floor."
        expect: {act: learned}
  - speaker: Darren
    day: 2
    turns:
      - say: "my two have had nothing to do all morning cos of the rain and they're going stir crazy"
        expect: {act: suggest, matches: "soft play"}
      - say: "cheers, thank you"
        expect: {act: welcome}
  - speaker: Aisha
    day: 3
    turns:
      - say: "the kids were bored earlier but they're happy as larry in the ball pit now"
        expect: {not_act: suggest}
