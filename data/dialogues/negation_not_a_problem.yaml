name: Negated statements are not problems
description: >
  "I am not freezing" is not a problem: the robot does not suggest a coat nor ask why. A negated
  weather statement does not make the day rainy either.
knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat, context: [temperature], taught_by: Max}
  - {problem: raining, cause: get wet, solution: take an umbrella, context: [weather], taught_by: Anna}
sessions:
  - speaker: Tina
    turns:
      - say: I am not freezing.
        expect: {act: chat, not_act: [suggest, ask_why]}
      - say: I'm not cold at all, actually.
        expect: {not_act: [suggest, ask_why]}
      - say: It isn't raining today.
        expect: {not_act: [suggest, ask_why]}
      - say: I'm going out.
        expect: {not_act: suggest, not_matches: umbrella}
      - say: I'm never hungry in the morning.
        expect: {not_act: [ask_why, suggest]}
  - speaker: Victor
    turns:
      - say: I don't feel tired.
        expect: {not_act: [ask_why, suggest]}
      - say: It's freezing!
        expect: {act: suggest, solution: wear a coat}
expect_no_knowledge:
  - {problem: tired}
  - {problem: hungry}
