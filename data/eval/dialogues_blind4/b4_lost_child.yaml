name: Helen loses her son, Raj loses his little boy; a son who lost his shoe is another problem
sessions:
  - speaker: Helen
    turns:
      - say: "Oh god. Oh god."
        expect: {act: [ask_bothered, ask_problem]}
      - say: "Yes! I can't find my son!"
        expect: {act: ask_why}
      - say: "He's only five, he'll be terrified"
        expect: {act: ask_solvable}
      - say: "yes please"
        expect: {act: ask_solution}
      - say: "Go to the information desk, they put out an announcement."
        expect: {act: learned}
  - speaker: Raj
    day: 2
    turns:
      - say: "I've lost my little boy, he was right here a second ago"
        expect: {act: suggest, matches: "information desk"}
  - speaker: Kate
    day: 2
    turns:
      - say: "My son's lost his shoe in the soft play."
        expect: {not_act: suggest, not_matches: "information desk|announcement"}
