# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Graham at the perfume counter teaches about a tired nose; Lucia benefits; a heavy cold is a different problem"
description: >
  Graham teaches that when he can't smell the difference between perfumes any more he'll buy the
  wrong one for his wife, and that sniffing coffee beans between perfumes fixes it. Next day Lucia
  (Spanish learner of English) says her nose smells nothing after so many perfumes and must be told
  about the coffee beans. On day 3 Hassan can't smell because of a heavy cold: a different problem.
sessions:
  - speaker: Graham
    day: 1
    turns:
      - say: "Ugh, this is hopeless."
        expect: {act: ask_bothered}
      - say: "Yes, sort of."
        expect: {act: ask_problem}
      - say: "I can't smell the difference between the perfumes any more."
        expect: {act: ask_why}
      - say: "I'll buy the wrong one for my wife."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "By sniffing the coffee beans between perfumes."
        expect: {act: learned}
  - speaker: Lucia
    day: 2
    turns:
      - say: "After so many perfumes my nose don't smell nothing now."
        expect: {act: suggest, matches: "coffee"}
      - say: "Muchas gracias, thank you!"
        expect: {act: welcome}
  - speaker: Hassan
    day: 3
    turns:
      - say: "I can't smell anything at all, I've had a heavy cold all week."
        expect: {not_act: suggest, not_matches: "coffee"}
expect_knowledge:
  - {problem: "can't smell the difference between the perfumes", cause: "buy the wrong one for my wife", solution: "sniff the coffee beans between perfumes"}
