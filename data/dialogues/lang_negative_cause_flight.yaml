name: A negative cause keeps its polarity (the flight)
description: >
  "I won't catch my flight" is stored as not catching the flight; a visitor who will catch
  theirs hears nothing about it, one who won't gets the taxi.
sessions:
  - speaker: Ann
    turns:
      - say: The train is late.
        expect: {act: ask_why, matches: "why the train being late is a problem"}
      - say: I won't catch my flight.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Take a taxi.
        expect: {act: learned}
  - speaker: Bob
    day: 2
    turns:
      - say: I'll catch my flight.
        expect: {not_act: suggest, not_matches: "avoid catching"}
  - speaker: Cleo
    day: 2
    turns:
      - say: I won't catch my flight!
        expect: {act: suggest, text: "In order to avoid not catching your flight, you should take a taxi."}
  - speaker: Dan
    day: 3
    turns:
      - say: The train is late.
        expect: {act: suggest, cause: "not catch my flight", solution: take a taxi}
expect_knowledge:
  - {problem: the train is late, cause: "not catch my flight", solution: take a taxi}
expect_no_knowledge:
  - {cause: catch my flight}
