name: A lesson in one sentence, with the condition first or last, meets the plain words and an idiom
sessions:
  - speaker: Ed
    turns:
      - say: If it rains you'll get wet, so take an umbrella.
        expect: {act: learned, text: "So if it rains, you'll get wet, and you should take an umbrella. Thank you, I will remember that."}
  - speaker: Gus
    day: 2
    turns:
      - say: It's raining cats and dogs.
        expect: {act: suggest, text: "In order to avoid getting wet, you should take an umbrella."}
  - speaker: Hal
    day: 2
    turns:
      - say: If your feet hurt, take the lift at the end of the hall.
        expect: {act: ask_why, matches: "take the lift at the end of the hall"}
      - say: I can't walk any further.
        expect: {act: learned}
  - speaker: Ivy
    day: 3
    turns:
      - say: My feet are killing me.
        expect: {act: suggest, solution: take the lift at the end of the hall}
expect_knowledge:
  - {problem: raining, cause: get wet, solution: take an umbrella}
  - {problem: my feet hurt, solution: take the lift at the end of the hall}
