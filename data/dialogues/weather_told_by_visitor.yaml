name: A visitor says it is pouring; the next one going out gets the umbrella
description: >
  The rain knowledge is learned on day 1. On day 2 nobody has set the world, but Abel remarks that
  it is pouring outside (a known problem, so he gets the umbrella himself); the statement also
  changes the situation of the day, so Bea, who is going home, gets the umbrella suggestion. On day 3 "It is not raining" changes nothing, and Carl gets nothing.
sessions:
  - speaker: Anna
    turns:
      - say: Oh, it's raining.
        expect: {act: ask_why}
      - say: Everybody gets wet.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Take an umbrella.
        expect: {act: learned}
  - speaker: Abel
    day: 2
    turns:
      - say: Hello!
        expect: {act: chat}
      - say: It's pouring outside.
        expect: {act: suggest, not_act: ask_why, solution: take an umbrella}
  - speaker: Bea
    day: 2
    turns:
      - say: I'm going home now.
        expect: {act: suggest, solution: take an umbrella}
  - speaker: Carl
    day: 3
    turns:
      - say: It is not raining.
        expect: {not_act: suggest}
      - say: I'm going out.
        expect: {act: chat, not_act: suggest}
