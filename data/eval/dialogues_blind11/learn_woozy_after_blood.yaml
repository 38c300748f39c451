name: "blind11: Graham teaches about \"I feel light-headed after giving blood.\"; Precious benefits, Ian (near miss) does not"
description: "Written blind on 2026-12-24. Setting: blood donation van in the car park. Teacher: Graham, a night-shift worker. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Graham"
    day: 1
    turns:
      - say: "Oh, for goodness' sake."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I feel light-headed after giving blood."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I might pass out."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By sitting down and eating a biscuit."
        expect: {act: learned}
  - speaker: "Precious"
    day: 2
    turns:
      - say: "I've just done my donation in the van and I'm feeling all woozy."
        expect: {act: suggest, matches: "biscuit"}
  - speaker: "Ian"
    day: 3
    turns:
      - say: "I felt a bit woozy after giving blood this morning, but I'm absolutely fine now."
        expect: {not_act: suggest}
