# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Bat teaches compass calibration for a drifting drone, Reto benefits
description: >
  Drone demo. Day 1 a Mongolian learner of English teaches that the drone always drifts to the
  left and will crash into the wall, and that the compass should be calibrated before flying.
  Day 2 a Swiss speaker says it "pulls to the left side, it will not fly straight". Day 3 a
  Pakistani speaker's drone will not take off at all: a different problem.
sessions:
  - speaker: Bat
    day: 1
    turns:
      - say: "Oh, is very annoying again."
        expect: {act: ask_bothered}
      - say: "Yes. Little bit."
        expect: {act: ask_problem}
      - say: "The drone is drifting to the left always."
        expect: {act: ask_why}
      - say: "It will crash into the wall."
        expect: {act: ask_solvable}
      - say: "Yes, can solve."
        expect: {act: ask_solution}
      - say: "Calibrate the compass before you fly."
        expect: {act: learned}
  - speaker: Reto
    day: 2
    turns:
      - say: "The drone always pulls to the left side, it will not fly straight."
        expect: {act: suggest, matches: "calibrat"}
      - say: "Merci, thank you very much."
        expect: {act: welcome}
  - speaker: Asma
    day: 3
    turns:
      - say: "The drone is not taking off at all, the propellers are not even spinning."
        expect: {not_act: suggest, not_matches: "calibrat"}
expect_knowledge:
  - {problem: "the drone is drifting to the left", cause: "crash into the wall", solution: "calibrate the compass"}
