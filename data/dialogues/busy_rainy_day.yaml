name: A busy rainy day - several visitors, several problems, nothing said twice
description: >
  Max and Anna teach on day 1 (freezing, rain). On rainy day 2 Tina is freezing and gets the coat;
  when she then says she is going out, the robot does not repeat the coat but adds the umbrella.
  Tom, in the past tense, was freezing all morning; Uwe asks what the robot knows; Vera says
  goodbye as she leaves into the rain and is reminded of the umbrella.
sessions:
  - speaker: Max
    turns:
      - say: It's freezing in here.
        expect: {act: ask_why}
      - say: You'll get cold.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: By wearing a coat.
        expect: {act: learned}
  - speaker: Anna
    turns:
      - say: It is raining and I hate it.
        expect: {act: ask_why}
      - say: I will get wet.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Take an umbrella.
        expect: {act: learned}
  - speaker: Tina
    day: 2
    world: {weather: rain}
    turns:
      - say: Good morning! I am freezing.
        expect: {act: suggest, text: "In order to avoid getting cold, you should wear a coat."}
      - say: OK. I'm going out now.
        expect:
          act: suggest
          solution: take an umbrella
          not_matches: coat
          text: In order to avoid getting wet, you should take an umbrella.
      - say: Thank you!
        expect: {act: welcome}
  - speaker: Tom
    day: 2
    turns:
      - say: I was freezing all morning.
        expect: {act: suggest, solution: wear a coat}
      - say: Why?
        expect: {act: explain, matches: "^Max told me on 14 December 2026"}
  - speaker: Uwe
    day: 2
    turns:
      - say: So, what have you learned?
        expect: {act: tell, matches: "I know 2 things.*Max told me.*Anna told me"}
  - speaker: Vera
    day: 2
    turns:
      - say: I'm leaving now, bye!
        expect: {act: [suggest, goodbye], solution: take an umbrella, matches: "umbrella.*Goodbye"}
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat}
  - {problem: raining, cause: get wet, solution: take an umbrella}
