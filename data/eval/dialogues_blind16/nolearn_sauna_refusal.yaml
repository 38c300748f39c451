name: "blind16: Viktor refuses to say why a too-hot sauna is a problem; nothing is learned from the refusal, Carol is given nothing from it"
description: >
  Spa and sauna. Viktor (a learner of English) says the sauna is too hot for him, and when asked
  why that is a problem he refuses to answer. A refusal is not a cause and must not be stored as
  one, and no solution can have been learned. On day 2 Carol finds the sauna too hot and must not
  get a suggestion.
sessions:
  - speaker: Viktor
    day: 1
    turns:
      - say: "Is very annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The sauna is too hot for me."
        expect: {act: ask_why}
      - say: "Mind your own business, I don't tell you."
        expect: {not_act: learned}
  - speaker: Carol
    day: 2
    turns:
      - say: "It's far too hot in that sauna, I feel faint."
        expect: {not_act: suggest, not_matches: "business|don't tell"}
expect_no_knowledge:
  - {cause: "mind your own business"}
  - {cause: "mind your own business, I don't tell you"}
