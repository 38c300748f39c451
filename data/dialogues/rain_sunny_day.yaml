name: Rain learned on day 1, no umbrella on a sunny day
description: >
  The same knowledge as the rainy-day suite, but on day 2 the sun shines: going out exposes Carla to
  the weather, and sunny weather raises no risk, so the robot does not mention an umbrella. On day 3
  it rains again and the suggestion comes back.
sessions:
  - speaker: Anna
    turns:
      - say: It is raining and I hate it.
        expect: {act: ask_why, matches: "why raining is a problem"}
      - say: I will get wet.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Take an umbrella.
        expect: {act: learned}
  - speaker: Carla
    day: 2
    world: {weather: sun}
    turns:
      - say: I am going out.
        expect: {act: chat, not_act: suggest, not_matches: umbrella}
      - say: Bye!
        expect: {act: goodbye}
  - speaker: Dan
    day: 3
    world: {weather: rain}
    turns:
      - say: I'm heading out.
        expect: {act: suggest, solution: take an umbrella}
