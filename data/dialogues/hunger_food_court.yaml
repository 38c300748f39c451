name: Hunger in the past tense and as a lack, then asked about
description: >
  Mona has not eaten since breakfast (a lack, said in the perfect tense); she explains she gets a
  headache, and that a sandwich from the food court helps. Nils asks what to do when he is hungry
  and hears it; Olivia, who says she is starving, gets it suggested.
sessions:
  - speaker: Mona
    turns:
      - say: I haven't eaten anything since breakfast.
        expect: {act: ask_why, matches: "why not eating anything is a problem"}
      - say: I always get a headache when I skip meals.
        expect: {act: ask_solvable}
      - say: yes, definitely
        expect: {act: ask_solution}
      - say: Grab a sandwich at the food court.
        expect: {act: learned}
      - say: Good night!
        expect: {act: goodbye}
  - speaker: Nils
    day: 2
    turns:
      - say: What should I do if I haven't eaten anything?
        expect: {act: tell, solution: grab a sandwich at the food court}
      - say: Tell me about headaches.
        expect: {act: tell, matches: "Mona told me"}
  - speaker: Olivia
    day: 2
    turns:
      - say: I have a headache.
        expect: {not_act: suggest}
      - say: I haven't eaten anything since breakfast!
        expect: {act: suggest, text: "In order to avoid getting a headache, you should grab a sandwich at the food court."}
expect_knowledge:
  - {problem: not eat anything, cause: get a headache, solution: grab a sandwich at the food court}
