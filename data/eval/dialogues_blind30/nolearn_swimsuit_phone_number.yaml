# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A Korean learner answers with a phone number; nothing is learned"
description: "Setting: swimwear shop. Day 1 Min-seo (Korean learner) runs the learning dialogue up to the solution question, then answers with a phone number ('Call my cousin on 07700 900456, she does alterations.'), which must not be learned. Day 2 Lakshmi (Tamil speaker) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Min-seo"
    day: 1
    turns:
      - say: "Aigoo, so annoying."
        expect: {act: ask_bothered}
      - say: "Yes, a little."
        expect: {act: ask_problem}
      - say: "The straps of this swimsuit dig into my shoulders."
        expect: {act: ask_why}
      - say: "It will hurt all day on the beach."
        expect: {act: ask_solvable}
      - say: "Yes, maybe."
        expect: {act: ask_solution}
      - say: "Call my cousin on 07700 900456, she does alterations."
        expect: {not_act: learned}
  - speaker: "Lakshmi"
    day: 2
    turns:
      - say: "These costume straps are cutting in my shoulders, very painful."
        expect: {not_act: suggest, not_matches: "07700|900456"}
expect_no_knowledge:
  - {problem: "straps dig into my shoulders", solution: "call my cousin on 07700 900456"}
