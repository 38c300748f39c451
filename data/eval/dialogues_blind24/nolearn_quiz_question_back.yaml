# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Sal (New Yorker) answers \"How?\" with a question back; nothing is learned, Ji-woo gets no suggestion"
description: >-
  Quiz night at the mall pub. The team cannot see the screen; the answer to "How?" is a sarcastic question, not a solution.
sessions:
  - speaker: "Sal"
    day: 1
    turns:
      - say: "Unbelievable. Un-be-lievable."
        expect: {act: "ask_bothered"}
      - say: "Yeah, you bet."
        expect: {act: "ask_problem"}
      - say: "Our team can't see the quiz screen from our table."
        expect: {act: "ask_why"}
      - say: "We're gonna miss the whole picture round."
        expect: {act: "ask_solvable"}
      - say: "Sure, probably."
        expect: {act: "ask_solution"}
      - say: "How should I know? Aren't you supposed to be the smart one?"
        expect: {not_act: "learned"}
  - speaker: "Ji-woo"
    day: 2
    turns:
      - say: "We cannot see the quiz screen from our table, there is a pillar."
        expect: {not_act: "suggest", not_matches: "smart one|should I know"}
expect_no_knowledge:
  - {problem: "can't see the quiz screen", solution: "how should I know"}
