name: "blind16: Gareth teaches the raised benches for not seeing the magic show, Mei benefits, Frank's quiet microphone is different"
description: >
  Magic show in the atrium. Day 1 Gareth (Welsh) cannot see the stage, will miss the tricks, and
  says to sit on the raised benches at the back. Day 2 Mei (Singlish) cannot see over the heads.
  Day 3 Frank cannot hear the magician, which sitting further back does not fix.
sessions:
  - speaker: Gareth
    day: 1
    turns:
      - say: "Duw, this is hopeless, isn't it."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I can't see the stage."
        expect: {act: ask_why}
      - say: "I'll miss all the tricks."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By sitting on the raised benches at the back."
        expect: {act: learned}
  - speaker: Mei
    day: 2
    turns:
      - say: "Cannot see the stage at all leh, so many heads in front of me."
        expect: {act: suggest, matches: "bench"}
      - say: "Thank you ah."
        expect: {act: welcome}
  - speaker: Frank
    day: 3
    turns:
      - say: "I can't hear the magician, his microphone is far too quiet."
        expect: {not_act: suggest, not_matches: "bench"}
expect_knowledge:
  - {solution: "sitting on the raised benches at the back"}
