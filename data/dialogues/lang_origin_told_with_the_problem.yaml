name: A problem said with where it came from ("My feet hurt from all this walking") keeps the origin, and the robot still asks why it is a problem
sessions:
  - speaker: Rita
    turns:
      - say: My feet hurt from all this walking.
        expect: {act: ask_why, matches: "^So it comes from .*walking\\. .*why your feet hurting is a problem"}
      - say: I can't walk any further.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Sit down on a bench.
        expect: {act: learned}
  - speaker: Sam
    day: 2
    turns:
      - say: My feet hurt.
        expect: {act: suggest, matches: "^If it comes from .*walking, you should sit down on a bench\\.$"}
expect_knowledge:
  - {problem: my feet hurt, solution: sit down on a bench, relation: origin}
  - {problem: my feet hurt, cause: "I can't walk any further", solution: sit down on a bench, relation: consequence}
