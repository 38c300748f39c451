name: A problem said with where it came from ("My feet hurt from all this walking") keeps the origin
sessions:
  - speaker: Rita
    turns:
      - say: My feet hurt from all this walking.
        expect: {act: ask_solvable, matches: "^So it comes from", not_act: ask_why}
      - say: Sit down on a bench.
        expect: {act: learned}
  - speaker: Sam
    day: 2
    turns:
      - say: My feet hurt.
        expect: {act: suggest, matches: "^If it comes from .*walking, you should sit down on a bench\\.$"}
expect_knowledge:
  - {problem: my feet hurt, solution: sit down on a bench, relation: origin}
expect_no_knowledge:
  - {relation: consequence}
