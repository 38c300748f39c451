name: "Connor teaches about feeling sick in the VR headset, Yuki benefits, Brandon's tight headset is different"
description: "VR experience. Paraphrase by a learner of English; near miss is a tight headset, not sickness. Written blind, 2026-12-24."
sessions:
  - speaker: "Connor"
    day: 1
    turns:
      - say: "Ugh, what a day."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The VR headset makes me feel sick."
        expect: {act: ask_why}
      - say: "I will throw up."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By sitting on the stool during the ride."
        expect: {act: learned}
  - speaker: "Yuki"
    day: 2
    turns:
      - say: "When I wear the VR glasses I am feeling very sick in my stomach."
        expect: {act: suggest, matches: "stool"}
      - say: "Thank you very much."
        expect: {act: welcome}
  - speaker: "Brandon"
    day: 3
    turns:
      - say: "The VR headset's too tight, it's squashing my head."
        expect: {not_act: suggest, not_matches: "stool"}
expect_knowledge:
  - {solution: "sit on the stool during the ride"}
