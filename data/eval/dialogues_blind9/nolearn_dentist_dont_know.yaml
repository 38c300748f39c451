name: "Dentist in the mall: the teacher does not know how to fix toothache"
description: >-
  Blind9 no-learning suite. Harry's answer to "How?" is don't know; the robot must not
  say that it learned, and Bev with the same problem on day 2 must not get a suggestion.
sessions:
  - speaker: Harry
    day: 1
    turns:
      - say: "this is so annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "My tooth is killing me."
        expect: {act: ask_why}
      - say: "I can't eat anything"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "no idea tbh, that's why I'm at the dentist lol"
        expect: {not_act: learned}
  - speaker: Bev
    day: 2
    turns:
      - say: "I've got raging toothache"
        expect: {not_act: suggest}
