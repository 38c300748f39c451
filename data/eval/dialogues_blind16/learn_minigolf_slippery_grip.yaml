name: "blind16: Declan teaches a golf glove for a slippery putter at the mini-golf, Priya benefits, Bob's short putter is different"
description: >
  Indoor mini-golf, Christmas Eve. Day 1 Declan (Irish) tells the robot that a slippery putter grip
  makes him mis-hit the ball and that a golf glove from the desk helps. Day 2 Priya says the same
  problem in her own words and must be offered the glove. Day 3 Bob's putter is too short, which a
  glove does not fix.
sessions:
  - speaker: Declan
    day: 1
    turns:
      - say: "Ah would you look at that, this is a right pain."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The grip on this putter is slippery."
        expect: {act: ask_why}
      - say: "I keep mis-hitting the ball."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By wearing one of the golf gloves from the desk."
        expect: {act: learned}
  - speaker: Priya
    day: 2
    turns:
      - say: "This putter keeps slipping about in my hand, it's so slippy."
        expect: {act: suggest, matches: "glove"}
      - say: "Oh thanks, good idea!"
        expect: {act: welcome}
  - speaker: Bob
    day: 3
    turns:
      - say: "This putter is way too short for me, I'm bent double on every hole."
        expect: {not_act: suggest, not_matches: "glove"}
expect_knowledge:
  - {solution: "wearing one of the golf gloves from the desk"}
