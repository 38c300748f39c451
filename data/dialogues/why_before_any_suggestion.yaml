name: "\"Why?\" when nothing was suggested, and during learning"
description: >
  Asked why in the middle of learning, the robot says why it asks and repeats its question; asked
  why with nothing suggested, it says so. Neither loses the learning dialogue's place.
sessions:
  - speaker: Gus
    turns:
      - say: Why?
        expect: {act: chat, text: "I have not suggested anything yet."}
      - say: I'm starving.
        expect: {act: ask_why}
      - say: Why do you ask?
        expect: {act: [chat, ask_why], matches: "help the next person who has the same problem.*why starving is a problem\\.$"}
      - say: I get grumpy.
        expect: {act: ask_solvable}
      - say: why?
        expect: {act: chat, matches: "Is it possible to solve this\\?$"}
      - say: Sure.
        expect: {act: ask_solution}
      - say: how come?
        expect: {act: chat, matches: "How\\?$"}
      - say: Get a snack from the bakery.
        expect: {act: learned}
expect_knowledge:
  - {problem: hungry, cause: get grumpy, solution: get a snack from the bakery}
