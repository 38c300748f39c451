name: Taught in one sentence (condition, consequence and advice), then suggested to the next person
description: >
  Ann teaches a whole triple in one sentence; it is committed before the robot thanks her, keeps
  the modifiers of the advice, and Bob, who only says that it is snowing, gets it suggested.
sessions:
  - speaker: Ann
    turns:
      - say: When it snows, the pavement gets slippery, so wear boots with a good grip.
        expect:
          act: learned
          text: "So when it snows, the pavement gets slippery, and you should wear boots with a good grip. Thank you, I will remember that."
      - say: Bye!
        expect: {act: goodbye}
  - speaker: Bob
    day: 2
    turns:
      - say: It's snowing.
        expect:
          act: suggest
          solution: wear boots with a good grip
          text: "In order to avoid the pavement getting slippery, you should wear boots with a good grip."
      - say: Thanks!
        expect: {act: welcome}
expect_knowledge:
  - {problem: snowing, cause: the pavement gets slippery, solution: wear boots with a good grip}
