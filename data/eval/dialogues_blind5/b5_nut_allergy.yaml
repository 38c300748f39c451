name: Rachel's daughter has a nut allergy, Paul's son allergic to nuts gets the allergen menu; Amy's son allergic to cats does not
description: Blind set 5. Allergies in the food court; the solution comes in the "By ..." form; the near miss is another allergy.
sessions:
  - speaker: Rachel
    turns:
      - say: "My daughter's got a nut allergy and I don't know what's safe to eat here"
        expect: {act: ask_why}
      - say: "she could have a really bad reaction"
        expect: {act: ask_solvable}
      - say: "Yes, easily"
        expect: {act: ask_solution}
      - say: "By asking the staff for the allergen menu, they all have to keep one"
        expect: {act: learned}
  - speaker: Paul
    day: 2
    turns:
      - say: "My son is allergic to nuts"
        expect: {act: suggest, matches: "allergen"}
  - speaker: Amy
    day: 2
    turns:
      - say: "my son's allergic to cats and his eyes are streaming"
        expect: {not_act: suggest, not_matches: "allergen"}
