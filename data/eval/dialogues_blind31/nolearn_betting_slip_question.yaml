# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Harriet answers with a question back about a swallowed betting slip; nothing is learned"
description: "Bookmaker. A barrister in a hurry answers 'How?' with a question back; Nadia (Malaysian) with the same problem must not be told it."
sessions:
  # day 1, bookmaker: the would-be teacher
  - speaker: "Harriet"
    day: 1
    turns:
      - say: "Oh, for heaven's sake, this is absurd."
        expect: {act: ask_bothered}
      - say: "Yes, obviously. Quickly, please."
        expect: {act: ask_problem}
      - say: "The betting machine has swallowed my slip."
        expect: {act: ask_why}
      - say: "I can't collect my winnings before my train."
        expect: {act: ask_solvable}
      - say: "Yes, yes."
        expect: {act: ask_solution}
      - say: "Why are you asking me? Aren't you supposed to know?"
        expect: {not_act: learned}
  # day 2: another person with the same problem must not get the bad answer
  - speaker: "Nadia"
    day: 2
    turns:
      - say: "The betting terminal ate my slip already, cannot get it back."
        expect: {not_act: suggest, not_matches: "asking me|supposed to know"}
expect_no_knowledge:
  - {problem: "betting machine has swallowed my slip", solution: "why are you asking me"}
  - {solution: "aren't you supposed to know"}
