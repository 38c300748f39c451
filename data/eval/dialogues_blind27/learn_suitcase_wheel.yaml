# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Mads learns about a broken suitcase wheel, Dwayne benefits, Farhana's forgotten lock code is different"
description: >
  Luggage shop. A Danish speaker teaches that a wheel broken off a suitcase means dragging it to the
  station, solved by borrowing a trolley from the car park entrance. A security guard on break has
  a castor snapped off his wheelie case; a Bangladeshi speaker forgot her lock code.
sessions:
  - speaker: Mads
    day: 1
    turns:
      - say: "Argh, this is just so typical."
        expect: {act: ask_bothered}
      - say: "Ja, actually yes."
        expect: {act: ask_problem}
      - say: "The wheel on my suitcase broke off."
        expect: {act: ask_why}
      - say: "I must drag it all the way to the train station."
        expect: {act: ask_solvable}
      - say: "Yes, I believe so."
        expect: {act: ask_solution}
      - say: "Borrow a trolley from the car park entrance."
        expect: {act: learned}
  - speaker: Dwayne
    day: 2
    turns:
      - say: "On my break and one of the little castors has come clean off my wheelie case, typical."
        expect: {act: suggest, matches: "trolley"}
      - say: "Cheers, buddy."
        expect: {act: welcome}
  - speaker: Farhana
    day: 3
    turns:
      - say: "My suitcase is locked and I have forgotten the code for it."
        expect: {not_act: suggest, not_matches: "trolley"}
expect_knowledge:
  - {problem: "the wheel on my suitcase broke", cause: "drag it to the station", solution: "borrow a trolley"}
