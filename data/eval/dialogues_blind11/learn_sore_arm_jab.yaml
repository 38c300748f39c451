name: "blind11: Ken teaches about \"My arm's really sore after my jab.\"; Shirley benefits, Mohammed (near miss) does not"
description: "Written blind on 2026-12-24. Setting: vaccination clinic. Teacher: Ken, an older man. Day 2 states the same problem in other words and must get the suggestion; day 3 is a near miss and must not."
sessions:
  - speaker: "Ken"
    day: 1
    turns:
      - say: "Oh, for heaven's sake."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My arm's really sore after my jab."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "It'll ache all day."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By holding a cold can against it."
        expect: {act: learned}
  - speaker: "Shirley"
    day: 2
    turns:
      - say: "Ooh, my arm's throbbing where they put the vaccine in."
        expect: {act: suggest, matches: "cold"}
  - speaker: "Mohammed"
    day: 3
    turns:
      - say: "I've got my vaccine appointment at two and I can't find the clinic."
        expect: {not_act: suggest}
