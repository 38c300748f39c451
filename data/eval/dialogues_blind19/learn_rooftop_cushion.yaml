# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Rooftop terrace in the rain: wet seats, grab a cushion from the café"
description: "Aroha (New Zealand) teaches that soaking wet seats give you a wet bum and the café lends cushions; Chidi finds all the chairs wet; Moira's seats were wet this morning but have dried (trouble over)."
sessions:
  - speaker: Aroha
    day: 1
    turns:
      - say: "Oh, yeah nah, this is a bit average."
        expect: {act: ask_bothered}
      - say: "Yeah, it is, eh."
        expect: {act: ask_problem}
      - say: "The seats on the terrace are soaking wet."
        expect: {act: ask_why}
      - say: "I'll get a wet bum."
        expect: {act: ask_solvable}
      - say: "Yeah, reckon so."
        expect: {act: ask_solution}
      - say: "Grab a cushion from the café."
        expect: {act: learned}
  - speaker: Chidi
    day: 2
    turns:
      - say: "All the chairs out here on the terrace are wet."
        expect: {act: suggest, matches: "cushion"}
      - say: "Thanks, that's handy."
        expect: {act: welcome}
  - speaker: Moira
    day: 3
    turns:
      - say: "The seats were soaking this morning, but the sun's dried them out now."
        expect: {not_act: suggest, not_matches: "cushion"}
expect_knowledge:
  - {problem: "seats on the terrace are wet", cause: "get a wet bum", solution: "grab a cushion from the café"}
