name: "Late-night opening in a heatwave: Dee teaches asking a café for tap water when the fountain is broken, Winston benefits, Hannah's fountain is fixed"
description: >
  Written blind (see README.md). Day 2 is a Jamaican-English speaker; day 3 is
  the same trouble already over.
sessions:
  - speaker: Dee
    day: 1
    turns:
      - say: "I can't cope with this."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The water fountain isn't working."
        expect: {act: ask_why}
      - say: "I'll get dehydrated in this heat."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By asking at any café for tap water, they have to give it you for free."
        expect: {act: learned}
  - speaker: Winston
    day: 2
    turns:
      - say: "Mi finish all mi water, an' di drinkin' fountain by di toilet nah work."
        expect: {act: suggest, matches: "tap water"}
      - say: "Tanks, bredda."
        expect: {act: welcome}
  - speaker: Hannah
    day: 3
    turns:
      - say: "The water fountain was broken earlier, but they've fixed it now, it's lovely and cold."
        expect: {not_act: suggest}
