# Suite blind34 / learn_tattoo_studio
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 tattoo studio: Shaz teaches aftercare cream for an itchy tattoo, Levan benefits, Salvo's healed long ago"
description: "Setting: the tattoo studio. Teacher: a Brummie. Day 2: a Georgian speaker. Day 3: a Sicilian speaker whose itch was last year."
sessions:
  - speaker: "Shaz"
    day: 1
    turns:
      - say: "Honestly, bab, what a day I'm havin'."
        expect: {act: "ask_bothered"}
      - say: "Ar, there is."
        expect: {act: "ask_problem"}
      - say: "Me new tattoo's itchy."
        expect: {act: "ask_why"}
      - say: "If I scratch it I'll ruin the ink."
        expect: {act: "ask_solvable"}
      - say: "Course it is, bab."
        expect: {act: "ask_solution"}
      - say: "Put aftercare cream on it and pat it, don't scratch."
        expect: {act: "learned"}
  - speaker: "Levan"
    day: 2
    turns:
      - say: "The fresh tattoo on my arm is itching very much"
        expect: {act: "suggest", matches: "cream"}
      - say: "Thank you, madloba."
        expect: {act: "welcome"}
  - speaker: "Salvo"
    day: 3
    turns:
      - say: "My tattoo it was itching last year, now is healed, all good"
        expect: {not_act: "suggest", not_matches: "cream"}
expect_knowledge:
  - {problem: "new tattoo is itchy", cause: "ruin the ink", solution: "put aftercare cream on it"}
