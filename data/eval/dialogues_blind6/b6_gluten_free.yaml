name: Hannah is coeliac and can't find food, Oliver gets the sushi tip; Zoe the vegan does not
description: Blind set 6. A diet problem in the food court; the near miss is a different diet.
sessions:
  - speaker: Hannah
    turns:
      - say: "I'm coeliac and there's literally nothing I can eat in this food court"
        expect: {act: ask_why}
      - say: "if I eat gluten I'm ill for days"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "the sushi place does loads of gluten free stuff, just ask them"
        expect: {act: learned}
  - speaker: Oliver
    day: 2
    turns:
      - say: "I can't eat gluten and I can't find any food here"
        expect: {act: suggest, matches: "sushi"}
  - speaker: Zoe
    day: 2
    turns:
      - say: "I'm vegan and there's nothing here I can eat"
        expect: {not_act: suggest, not_matches: "sushi"}
