# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Asif answers how to get signal with a phone number; nothing is learned
description: >
  Phone contract desk. A Pakistani speaker complains his phone has no signal in the mall, so
  his wife cannot call him, agrees it can be solved, then gives his cousin's phone number as
  the "solution". Nothing may be learned or passed on; on day 2 a Russian speaker with no
  bars on her phone must not be given the number.
sessions:
  - speaker: Asif
    day: 1
    turns:
      - say: "Very frustrating, this, very frustrating."
        expect: {act: ask_bothered}
      - say: "Yes, please, something is there."
        expect: {act: ask_problem}
      - say: "My phone has no signal in the mall."
        expect: {act: ask_why}
      - say: "My wife cannot call me."
        expect: {act: ask_solvable}
      - say: "Yes, of course."
        expect: {act: ask_solution}
      - say: "Just call my cousin on 07700 900123, he fixes everything."
        expect: {not_act: learned}
  - speaker: Olga
    day: 2
    turns:
      - say: "Phone shows no bars at all here, I cannot make call."
        expect: {not_act: suggest, not_matches: "07700|900 ?123|cousin"}
expect_no_knowledge:
  - {problem: "phone has no signal", solution: "call my cousin"}
