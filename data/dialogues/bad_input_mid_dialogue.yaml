name: Bad input in the middle of learning keeps the dialogue's place
description: >
  While the robot is learning about freezing, Max's cat walks over the keyboard: empty lines,
  gibberish, symbols, SQL, ASP and a very long line. Each time the robot says it did not understand
  and asks its question again; then the dialogue goes on where it was and learns the right triple.
sessions:
  - speaker: Max
    turns:
      - say: It is so Annoying.
        expect: {act: ask_bothered}
      - say: ""
        expect: {act: clarify, matches: "Is something bothering you\\?$"}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "asdfgh qwertz"
        expect: {act: [clarify], matches: "So what is the problem\\?$"}
      - say: It is freezing.
        expect: {act: ask_why}
      - say: "!!!???"
        expect: {act: clarify, matches: "why freezing is a problem\\.$"}
      - say: "'; DROP TABLE triples; --"
        expect: {act: clarify, not_act: ask_solvable, matches: "why freezing is a problem\\.$"}
      - say: "freezing\"). #show. x :- y."
        expect: {act: clarify, matches: "why freezing is a problem\\.$"}
      - say: "   \t  "
        expect: {act: clarify, matches: "why freezing is a problem\\.$"}
      - say: I will get cold.
        expect: {act: ask_solvable}
      - say: "%$#@!"
        expect: {act: clarify, matches: "Is it possible to solve this\\?$"}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "<script>alert(1)</script>"
        expect: {act: clarify, matches: "How\\?$"}
      - say: "zzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzzz"
        expect: {act: clarify, matches: "How\\?$"}
      - say: By wearing a coat.
        expect: {act: learned, text: "OK, good to know."}
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat}
expect_no_knowledge:
  - {cause: DROP TABLE triples}
  - {solution: alert}
