# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Camila teaches that food sticking to a steel pan wants the pan heated first; Sandra benefits"
description: "Cookware demo kitchen. A Chilean speaker teaches; a woman with a heavy cold writes as she sounds about her eggs gluing to her new steel pan; a man in ALL CAPS has a wobbly pan handle, a different trouble."
sessions:
  - speaker: "Camila"
    day: 1
    turns:
      - say: "Ay, what a night, po."
        expect: {act: ask_bothered}
      - say: "Yes, something, si."
        expect: {act: ask_problem}
      - say: "Everything sticks to my new steel frying pan."
        expect: {act: ask_why}
      - say: "The eggs will tear and the food will burn on the bottom."
        expect: {act: ask_solvable}
      - say: "Yes, of course."
        expect: {act: ask_solution}
      - say: "Heat the pan well before you put the oil in."
        expect: {act: learned}
  - speaker: "Sandra"
    day: 2
    turns:
      - say: "Everythig I cook gets stuck to the bottob of by dew steel pad, the eggs especially."
        expect: {act: suggest, matches: "heat"}
      - say: "Oh thadk you, that's kide."
        expect: {act: welcome}
  - speaker: "Gary"
    day: 3
    turns:
      - say: "THE HANDLE ON MY FRYING PAN HAS GONE WOBBLY, THE SCREW KEEPS COMING LOOSE"
        expect: {not_act: suggest, not_matches: "heat"}
expect_knowledge:
  - {problem: "everything sticks to my steel frying pan", cause: "the eggs will tear and burn", solution: "heat the pan before putting the oil in"}
