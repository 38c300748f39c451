name: "Toy shop at half term: Leanne teaches that a dead new toy needs batteries, Grandad Frank benefits, Chloe's broken wheel gets nothing"
description: >
  Written blind (see README.md). Day 2 is a grandad out with a toddler; day 3
  is a toy that is broken, not without power.
sessions:
  - speaker: Leanne
    day: 1
    turns:
      - say: "Oh, you are joking me."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The remote control car we just bought won't go."
        expect: {act: ask_why}
      - say: "My boy will be heartbroken."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By buying batteries, they don't come in the box."
        expect: {act: learned}
  - speaker: Frank
    day: 2
    turns:
      - say: "We've just unwrapped this robot toy for the wee one and it's completely dead, it doesn't even light up."
        expect: {act: suggest, matches: "batter"}
      - say: "Thanks, pal."
        expect: {act: welcome}
  - speaker: Chloe
    day: 3
    turns:
      - say: "The wheel's snapped clean off my son's new toy car."
        expect: {not_act: suggest}
