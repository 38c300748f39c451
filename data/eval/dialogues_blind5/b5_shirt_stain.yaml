name: Marco is annoyed about ketchup on his shirt, Dan's stained shirt gets the stain remover; Will's torn shirt does not
description: Blind set 5. The opening follows the background's pattern (annoyed, bothered, problem); the near miss is a tear.
sessions:
  - speaker: Marco
    turns:
      - say: "Oh it's so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I've got ketchup all down my white shirt"
        expect: {act: ask_why}
      - say: "I've got a job interview in an hour"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "Get a stain remover pen from the supermarket"
        expect: {act: learned}
  - speaker: Dan
    day: 2
    turns:
      - say: "there's a big stain on my shirt"
        expect: {act: suggest, matches: "stain remover"}
  - speaker: Will
    day: 2
    turns:
      - say: "Ripped my shirt on a nail, great"
        expect: {not_act: suggest, not_matches: "stain remover"}
