name: An idiom is not read literally - "I can't bear this noise" is about the noise
description: >
  The complaint is about the noise, not the lack "not being able to bear the noise"; what is
  learned from it meets the plain words and other idioms for the same thing.
sessions:
  - speaker: Mia
    turns:
      - say: I can't bear this noise.
        expect: {act: ask_why, matches: "why this noise is a problem", not_matches: "bear"}
      - say: I will get a headache.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: You should wear earplugs.
        expect: {act: learned}
  - speaker: Ned
    day: 2
    turns:
      - say: The noise is driving me up the wall.
        expect: {act: suggest, solution: wear earplugs, text: "In order to avoid getting a headache, you should wear earplugs."}
  - speaker: Oli
    day: 2
    turns:
      - say: I'm fed up with the noise.
        expect: {act: suggest, solution: wear earplugs}
expect_knowledge:
  - {problem: the noise, cause: get a headache, solution: wear earplugs}
expect_no_knowledge:
  - {problem: not be able to bear the noise}
