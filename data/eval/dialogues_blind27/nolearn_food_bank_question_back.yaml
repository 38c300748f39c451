# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Hetal answers the robot's How? with a question back about a full food bank bin; nothing is learned"
description: >
  Food bank collection point. A Gujarati speaker finds the collection bin full and answers "How?"
  with a question back at the robot. Nothing may be learned; on day 2 a security guard on break
  with the same overflowing box must not get a suggestion.
sessions:
  - speaker: Hetal
    day: 1
    turns:
      - say: "Hai Ram, what to do now."
        expect: {act: ask_bothered}
      - say: "Yes, yes."
        expect: {act: ask_problem}
      - say: "The food bank collection bin is full."
        expect: {act: ask_why}
      - say: "I have nowhere to leave my tins."
        expect: {act: ask_solvable}
      - say: "Yes, surely."
        expect: {act: ask_solution}
      - say: "Why are you asking me? Aren't you the clever robot?"
        expect: {not_act: learned}
  - speaker: Dwayne
    day: 2
    turns:
      - say: "The food bank box by the exit is overflowing, there's no room for anything."
        expect: {not_act: suggest, not_matches: "clever robot|why are you asking"}
expect_no_knowledge:
  - {problem: "the food bank collection bin is full", solution: "why are you asking me"}
