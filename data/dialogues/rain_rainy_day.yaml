name: Rain learned on day 1, umbrella suggested on a rainy day 2
description: >
  Anna teaches that rain gets you wet and an umbrella helps. On a rainy day, Ben only says he is
  going out: the robot infers he will be exposed to the rain and suggests the umbrella unasked.
sessions:
  - speaker: Anna
    turns:
      - say: Ugh, it's raining AGAIN.
        expect: {act: ask_why, matches: "why raining is a problem"}
      - say: Well, I'll get wet, obviously.
        expect: {act: ask_solvable}
      - say: Sure.
        expect: {act: ask_solution}
      - say: Take an umbrella with you.
        expect: {act: learned}
  - speaker: Ben
    day: 2
    world: {weather: rain}
    turns:
      - say: Good morning!
        expect: {act: chat}
      - say: I'm going out now.
        expect:
          act: suggest
          cause: get wet
          solution: take an umbrella
          text: In order to avoid getting wet, you should take an umbrella.
      - say: Thanks a lot!
        expect: {act: welcome}
expect_knowledge:
  - {problem: raining, cause: get wet, solution: take an umbrella}
