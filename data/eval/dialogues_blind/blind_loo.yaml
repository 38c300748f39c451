name: Needing the toilet urgently, British and American wording
sessions:
  - speaker: Sophie
    turns:
      - say: I'm desperate for the loo!
        expect: {act: ask_why}
      - say: "I'm going to wet myself"
        expect: {act: ask_solvable}
      - say: "Yes!!"
        expect: {act: ask_solution}
      - say: Use the toilets next to the food court, they're the closest.
        expect: {act: learned}
  - speaker: Brad
    day: 2
    turns:
      - say: I really need to use the restroom.
        expect: {act: suggest, matches: "toilet"}
      - say: Thanks man
        expect: {act: welcome}
