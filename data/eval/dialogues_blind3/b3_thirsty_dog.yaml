name: Lena's dog is thirsty; Sam's pup is too; a hungry person gets no water bowl
sessions:
  - speaker: Lena
    turns:
      - say: My dog is so thirsty, poor thing.
        expect: {act: ask_why}
      - say: He'll overheat in this weather.
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: Ask for a water bowl at the pet shop, they always have one out.
        expect: {act: learned}
  - speaker: Sam
    day: 2
    turns:
      - say: Our pup is really thirsty.
        expect: {act: suggest, matches: "water bowl"}
  - speaker: Rita
    day: 3
    turns:
      - say: I'm hungry.
        expect: {not_act: suggest, not_matches: "water bowl"}
