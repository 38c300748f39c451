# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Bill teaches that mouldy black grout wants bicarbonate and vinegar; Neema benefits"
description: "Tile and flooring samples. A Devon fisherman teaches; a Tanzanian Swahili speaker sees dark fungus lines between her tiles; an overly precise engineer's cracked tile is a different trouble."
sessions:
  - speaker: "Bill"
    day: 1
    turns:
      - say: "Proper miserable, this is, my ansum."
        expect: {act: ask_bothered}
      - say: "Ar, yes, summat is."
        expect: {act: ask_problem}
      - say: "The grout between my shower tiles has gone black with mould."
        expect: {act: ask_why}
      - say: "The whole bathroom will stink and the tiles will come loose."
        expect: {act: ask_solvable}
      - say: "Yes, I reckon tis."
        expect: {act: ask_solution}
      - say: "Scrub it with bicarbonate of soda and white vinegar."
        expect: {act: learned}
  - speaker: "Neema"
    day: 2
    turns:
      - say: "In my bathroom the lines between the tiles are becoming dark, like fungus is growing there."
        expect: {act: suggest, matches: "vinegar"}
      - say: "Asante sana, thank you."
        expect: {act: welcome}
  - speaker: "Graham"
    day: 3
    turns:
      - say: "One of my floor tiles has a 3 mm hairline crack where I dropped a cast-iron casserole."
        expect: {not_act: suggest, not_matches: "vinegar"}
expect_knowledge:
  - {problem: "grout has gone black with mould", cause: "bathroom will stink", solution: "scrub with bicarbonate of soda and vinegar"}
