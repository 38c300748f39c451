name: A chain of causes - rain gets you wet, getting wet gives you a cold
description: >
  Anna knows that rain gets you wet but not how to avoid it. Bruno teaches that getting wet makes
  you catch a cold and that drying off with a towel helps. On a rainy day Cleo only says she is
  going out: the robot follows the chain (rain -> get wet -> catch a cold) and suggests what avoids
  the cold; "Why?" names Bruno.
sessions:
  - speaker: Anna
    turns:
      - say: It's pouring again!
        expect: {act: ask_why, matches: "why pouring is a problem"}
      - say: You get wet.
        expect: {act: ask_solvable}
      - say: Not really, no.
        expect: {act: sympathize}
  - speaker: Bruno
    turns:
      - say: Getting wet is awful.
        expect: {act: ask_why, matches: "why getting wet is a problem"}
      - say: I could catch a cold.
        expect: {act: ask_solvable}
      - say: Yup.
        expect: {act: ask_solution}
      - say: Dry yourself off with a towel.
        expect: {act: learned}
  - speaker: Cleo
    day: 2
    world: {weather: rain}
    turns:
      - say: I'm going out for a walk.
        expect:
          act: suggest
          cause: catch a cold
          solution: dry yourself off with a towel
          text: In order to avoid catching a cold, you should dry yourself off with a towel.
      - say: Why?
        expect: {act: explain, matches: "Bruno told me"}
expect_knowledge:
  - {problem: pouring, cause: get wet}
  - {problem: get wet, cause: catch a cold, solution: dry yourself off with a towel}
