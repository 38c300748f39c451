name: "Grace (pregnant) teaches the robot about being thirsty; Zoe gets the suggestion; Olu is hungry, not thirsty"
description: >
  Blind suite (written 24 December 2026). Day 2 says "parched" and "mouth like sandpaper";
  day 3 is hunger, a close but different need.
sessions:
  - speaker: Grace
    day: 1
    turns:
      - say: "Oh, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I'm really thirsty."
        expect: {act: ask_why}
      - say: "I'll get dizzy."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By getting a cup of water from the free fountain by the toilets."
        expect: {act: learned}
  - speaker: Zoe
    day: 2
    turns:
      - say: "I'm absolutely parched, my mouth's like sandpaper"
        expect: {act: suggest, matches: "water|fountain"}
      - say: "Thank you."
        expect: {act: welcome}
  - speaker: Olu
    day: 3
    turns:
      - say: "I'm starving, I haven't eaten a thing since breakfast"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "get a cup of water from the free fountain by the toilets"}
