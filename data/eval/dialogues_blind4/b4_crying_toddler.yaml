name: Chloe's little one won't stop crying, Dan's toddler screams the place down
sessions:
  - speaker: Chloe
    turns:
      - say: "My little one won't stop crying."
        expect: {act: ask_why}
      - say: "Everyone keeps staring at us and she's getting herself in a right state"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "take her to the quiet room by the baby change"
        expect: {act: learned}
  - speaker: Dan
    day: 2
    turns:
      - say: "Our toddler is screaming the place down."
        expect: {act: suggest, matches: "quiet room"}
      - say: "Cheers mate."
        expect: {act: welcome}
expect_knowledge:
  - {solution: "take her to the quiet room by the baby change"}
