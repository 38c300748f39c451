# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Jo answers how to stop a runny nose with a non-answer; nothing is learned
description: >
  Carol service in the mall chapel, Christmas night. A woman with a streaming cold complains
  that her nose won't stop running, so she'll be sniffing all through Silent Night, agrees it
  can be solved, then has no answer ("Dunno, really"). Nothing may be learned; on day 2 an
  Austrian whose nose is running like a tap must not be told "dunno".
sessions:
  - speaker: Jo
    day: 1
    turns:
      - say: "Ugh, this is rubbish."
        expect: {act: ask_bothered}
      - say: "Yeah, a bit."
        expect: {act: ask_problem}
      - say: "My nose won't stop running."
        expect: {act: ask_why}
      - say: "I'll be sniffing all the way through Silent Night."
        expect: {act: ask_solvable}
      - say: "Yes, probably."
        expect: {act: ask_solution}
      - say: "Dunno, really. No idea."
        expect: {not_act: learned}
  - speaker: Florian
    day: 2
    turns:
      - say: "My nose is running like a tap, in the middle of the carols."
        expect: {not_act: suggest, not_matches: "dunno|no idea"}
expect_no_knowledge:
  - {problem: "nose won't stop running", solution: "dunno"}
