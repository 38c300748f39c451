# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Sione teaches that hire skates rubbing blisters want two pairs of thick socks; Trev benefits"
description: "Roller-skating rink. A Samoan speaker teaches; a Lincolnshire market trader's rental boots rub his feet raw; a Swiss German speaker's snapped lace is a different trouble."
sessions:
  - speaker: "Sione"
    day: 1
    turns:
      - say: "Aue, tonight is hard, bro."
        expect: {act: ask_bothered}
      - say: "Ioe, yes, something is."
        expect: {act: ask_problem}
      - say: "The hire skates are rubbing blisters on my heels."
        expect: {act: ask_why}
      - say: "I won't be able to walk to work tomorrow."
        expect: {act: ask_solvable}
      - say: "Yes, I reckon so."
        expect: {act: ask_solution}
      - say: "Wear two pairs of thick socks inside the boots."
        expect: {act: learned}
  - speaker: "Trev"
    day: 2
    turns:
      - say: "These rental boots are rubbin the backs o me feet raw, duck."
        expect: {act: suggest, matches: "sock"}
      - say: "Ta very much, duck."
        expect: {act: welcome}
  - speaker: "Reto"
    day: 3
    turns:
      - say: "The lace of my skate is broken, it snapped just now in my hand."
        expect: {not_act: suggest, not_matches: "sock"}
expect_knowledge:
  - {problem: "hire skates rub blisters on my heels", cause: "not able to walk to work", solution: "wear two pairs of thick socks"}
