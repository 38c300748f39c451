name: "Perfume counter: a nose that can no longer tell testers apart"
description: >-
  Blind9 learning suite. Helen teaches problem, cause and solution on day 1 in the order of
  the background's example; Marcus states the same problem in other words on day 2 and must get
  the suggestion; Leanne has a near miss on day 3 and must not.
sessions:
  - speaker: Helen
    day: 1
    turns:
      - say: "this is really annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "I can't smell the perfumes anymore."
        expect: {act: ask_why}
      - say: "I'll end up buying the wrong one for my sister"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By sniffing the coffee beans on the counter between perfumes."
        expect: {act: learned}
  - speaker: Marcus
    day: 2
    turns:
      - say: "after about the fifth tester everything just smells the same to me, my nose has given up"
        expect: {act: suggest, matches: "coffee"}
      - say: "ha, thanks"
        expect: {act: welcome}
  - speaker: Leanne
    day: 3
    turns:
      - say: "this perfume's giving me a splitting headache"
        expect: {not_act: suggest}
