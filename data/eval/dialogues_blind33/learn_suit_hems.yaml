# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Hamish teaches that suit trousers too long want pinning up with safety pins; Lwazi benefits"
description: "Bridal and suit shop. An Edinburgh lawyer teaches; a Xhosa speaker's suit pants drag under his shoes; a Bajan grandmother's tight jacket is a different trouble."
sessions:
  - speaker: "Hamish"
    day: 1
    turns:
      - say: "Well. This is hardly ideal."
        expect: {act: ask_bothered}
      - say: "Yes, I'm afraid something is."
        expect: {act: ask_problem}
      - say: "The trousers of my morning suit are too long and I keep treading on the hems."
        expect: {act: ask_why}
      - say: "I shall trip walking down the aisle at my daughter's wedding."
        expect: {act: ask_solvable}
      - say: "I believe it is, yes."
        expect: {act: ask_solution}
      - say: "By pinning the hems up with safety pins until the tailor can alter them."
        expect: {act: learned}
  - speaker: "Lwazi"
    day: 2
    turns:
      - say: "Eish, the suit pants are dragging on the floor under my shoes, I am standing on them."
        expect: {act: suggest, matches: "safety"}
      - say: "Enkosi, thank you my friend."
        expect: {act: welcome}
  - speaker: "Gloria"
    day: 3
    turns:
      - say: "Darlin, dis jacket too tight across de shoulders, I cyan lift my arms at all."
        expect: {not_act: suggest, not_matches: "safety"}
expect_knowledge:
  - {problem: "suit trousers are too long", cause: "trip walking down the aisle", solution: "pin the hems up with safety pins"}
