name: Aaron's dog is thirsty, Maggie's dog gets the water-bowl tip; Bob's dog needing a wee does not
description: Blind set 5. A problem about a pet; the near miss is another dog problem.
sessions:
  - speaker: Aaron
    turns:
      - say: "The dog's panting like mad, he's really thirsty"
        expect: {act: ask_why}
      - say: "he could get poorly in this heat"
        expect: {act: ask_solvable}
      - say: "Yeah"
        expect: {act: ask_solution}
      - say: "Get him a drink from the water bowl outside the pet shop"
        expect: {act: learned}
  - speaker: Maggie
    day: 2
    turns:
      - say: "my dog is thirsty"
        expect: {act: suggest, matches: "bowl"}
      - say: "Thank you."
        expect: {act: welcome}
  - speaker: Bob
    day: 2
    turns:
      - say: "the dog's desperate for a wee"
        expect: {not_act: suggest, not_matches: "bowl"}
