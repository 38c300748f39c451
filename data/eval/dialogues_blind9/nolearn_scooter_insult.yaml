name: "Mobility scooter hire desk: the teacher answers with an insult"
description: >-
  Blind9 no-learning suite. Norman's answer to "How?" is an insult; the robot must not
  say that it learned, and Edna with the same problem on day 2 must not get a suggestion.
sessions:
  - speaker: Norman
    day: 1
    turns:
      - say: "it's so annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "The battery on my hired scooter is flat."
        expect: {act: ask_why}
      - say: "I'm stuck here, I can't walk far"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "work it out yourself you useless pile of scrap"
        expect: {not_act: learned}
  - speaker: Edna
    day: 2
    turns:
      - say: "my scooter's conked out, there's no charge left in it"
        expect: {not_act: suggest}
