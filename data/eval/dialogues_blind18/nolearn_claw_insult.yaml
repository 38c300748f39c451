# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Liam at the amusement arcade answers the solution question with an insult; nothing is learned"
description: >
  Liam complains that the claw machine keeps dropping the teddy and his daughter will be gutted, but
  when asked how to solve it he only insults the robot. Nothing may be learned, and next day Chen,
  with the same trouble, must not get a suggestion.
sessions:
  - speaker: Liam
    day: 1
    turns:
      - say: "Ugh, come on!"
        expect: {act: ask_bothered}
      - say: "Yeah."
        expect: {act: ask_problem}
      - say: "The claw machine keeps dropping the teddy."
        expect: {act: ask_why}
      - say: "My daughter will be gutted."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Stop asking stupid questions, you overgrown toaster."
        expect: {not_act: learned}
  - speaker: Chen
    day: 2
    turns:
      - say: "The grabber machine keeps letting go of the toy right at the top."
        expect: {not_act: suggest, not_matches: "toaster|stupid"}
expect_no_knowledge:
  - {problem: "claw machine keeps dropping the teddy", solution: "stop asking stupid questions, you overgrown toaster"}
