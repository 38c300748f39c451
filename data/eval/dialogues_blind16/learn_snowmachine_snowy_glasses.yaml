name: "blind16: Barry teaches a microfibre cloth for glasses covered in fake snow, Lola benefits, Harold's lost spectacles are different"
description: >
  Snow machine in the atrium. Day 1 Barry (Brummie) has fake snow all over his glasses, cannot see
  where he is walking, and wipes them with a microfibre cloth. Day 2 Lola says the snow stuff is
  all over her specs. Day 3 Harold (older, formal) has lost his spectacles, which a cloth does not
  fix.
sessions:
  - speaker: Barry
    day: 1
    turns:
      - say: "Oh ar, this is doin' me 'ead in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My glasses are covered in fake snow."
        expect: {act: ask_why}
      - say: "I can't see where I'm walking."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By wiping them with a microfibre cloth."
        expect: {act: learned}
  - speaker: Lola
    day: 2
    turns:
      - say: "this snow machine stuff is all over my specs, i cant see"
        expect: {act: suggest, matches: "cloth"}
      - say: "thank u"
        expect: {act: welcome}
  - speaker: Harold
    day: 3
    turns:
      - say: "I appear to have mislaid my spectacles somewhere near the snow machine."
        expect: {not_act: suggest, not_matches: "cloth"}
expect_knowledge:
  - {solution: "wiping them with a microfibre cloth"}
