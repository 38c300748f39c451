name: Quotes, apostrophes and code-like text while teaching
description: >
  Real answers may contain quotes and apostrophes: they are stored as words. Text that looks like
  ASP or SQL in the middle of a learning dialogue is refused in words, and the rules are not changed
  by it: the next person still gets the right suggestion.
sessions:
  - speaker: Paul
    turns:
      - say: "I'm freezing\"). #show. x :- y."
        expect: {act: clarify, text: "Sorry, I can only read words, not symbols or code."}
      - say: I'm freezing.
        expect: {act: ask_why}
      - say: "cold(X) :- freezing(X)."
        expect: {act: clarify, matches: "why freezing is a problem\\.$"}
      - say: I'll get cold.
        expect: {act: ask_solvable}
      - say: "yes'); DELETE FROM triple; --"
        expect: {act: clarify, matches: "Is it possible to solve this\\?$"}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Wear your dad's old "winter" coat.
        expect: {act: learned}
  - speaker: Rita
    day: 2
    turns:
      - say: I am freezing.
        expect:
          act: suggest
          solution: wear your dad's old winter coat
          text: In order to avoid getting cold, you should wear your dad's old winter coat.
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear your dad's old winter coat}
expect_no_knowledge:
  - {solution: DELETE FROM triple}
  - {cause: "cold(X)"}
