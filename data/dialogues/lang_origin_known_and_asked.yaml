name: Knowledge of an origin is asked about, completed and told in words that fit it
knowledge:
  - {problem: my stomach hurts, cause: eat too much cake, relation: origin, taught_by: Ida}
sessions:
  - speaker: Jon
    turns:
      - say: My stomach hurts.
        expect:
          act: ask_solvable
          matches: "^I know that your stomach \\w+ can come from eating (too )?much cake, but I do not know what helps yet\\. Is it possible to solve this\\?$"
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Drink a peppermint tea.
        expect: {act: learned}
  - speaker: Kim
    turns:
      - say: My back hurts.
        expect: {act: ask_why}
      - say: Use a trolley.
        expect: {act: ask_why, not_act: learned}
      - say: I carried heavy bags.
        expect: {act: learned}
  - speaker: Liv
    day: 2
    turns:
      - say: What can I do when my stomach hurts?
        expect: {act: tell, matches: "^If it comes from eating (too )?much cake, you should drink a peppermint tea\\.$"}
      - say: What do you know about my back hurting?
        expect: {act: tell, matches: "can come from carrying heavy bags, and you can use a trolley to keep that from happening", not_matches: "to avoid"}
expect_knowledge:
  - {problem: my stomach hurts, cause: eat too much cake, solution: drink a peppermint tea, relation: origin}
  - {problem: my back hurts, cause: carry heavy bags, solution: use a trolley, relation: origin}
expect_no_knowledge:
  - {relation: consequence}
