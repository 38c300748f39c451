name: The explanation names both the person who found the problem and the one who solved it
description: >
  Rosa knows why noise is a problem but not how to solve it; Sam supplies the solution the next day;
  on day 3 Tom asks why and hears both names.
sessions:
  - speaker: Rosa
    turns:
      - say: It's way too loud in here.
        expect: {act: ask_why, matches: "why"}
      - say: I can't concentrate.
        expect: {act: ask_solvable}
      - say: I don't think so.
        expect: {act: sympathize}
  - speaker: Sam
    day: 2
    turns:
      - say: Gosh, it is so loud!
        expect: {act: ask_solvable, matches: "concentrate"}
      - say: "yes"
        expect: {act: ask_solution}
      - say: Wear some earplugs.
        expect: {act: learned}
  - speaker: Tom
    day: 3
    turns:
      - say: It's too loud.
        expect: {act: suggest, solution: wear some earplugs}
      - say: Why?
        expect: {act: explain, matches: "Rosa told me on 14 December 2026.*Sam told me on 15 December 2026"}
