# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Mae teaches that a fogged camera lens should warm up in the bag; Thao benefits"
description: >
  Camera shop. Day 1 Mae (American Southern) teaches: her camera lens keeps fogging up; all her
  pictures come out blurry; let it warm up in the bag for ten minutes.
  Day 2 Thao, a Vietnamese learner, says the lens is misty after coming in from the cold and must be
  told to let it warm up. Day 3 Tamsin (Cornish) has lost her lens cap: no such suggestion.
sessions:
  - speaker: "Mae"
    day: 1
    turns:
      - say: "Well, ain't this just my luck."
        expect: {act: "ask_bothered"}
      - say: "Yes sir, it sure is."
        expect: {act: "ask_problem"}
      - say: "My camera lens keeps fogging up."
        expect: {act: "ask_why"}
      - say: "All my pictures come out blurry."
        expect: {act: "ask_solvable"}
      - say: "I reckon so, yeah."
        expect: {act: "ask_solution"}
      - say: "Let it warm up in the bag for ten minutes."
        expect: {act: "learned"}
  - speaker: "Thao"
    day: 2
    turns:
      - say: "The lens is misty, I just come in from the cold outside."
        expect: {act: "suggest", matches: "warm"}
      - say: "Oh, thank you so much."
        expect: {act: "welcome"}
  - speaker: "Tamsin"
    day: 3
    turns:
      - say: "I've lost me lens cap, think I dropped it out by the fountain."
        expect: {not_act: "suggest", not_matches: "warm"}
expect_knowledge:
  - {problem: "lens fogging up", cause: "pictures come out blurry", solution: "let it warm up in the bag"}
