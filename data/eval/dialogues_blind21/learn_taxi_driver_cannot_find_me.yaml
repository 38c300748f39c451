# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Thandi teaches about taxi driver can't find me at the taxi app pickup point, Tyler benefits"
description: "Setting: taxi app pickup point. Teacher Thandi (South African, shift worker) on day 1; Tyler (text speak) states the same problem in other words on day 2; Fatima (Arabic learner of English) on day 3 is a near miss: can't find the phone, not the driver can't find me."
sessions:
  - speaker: "Thandi"
    turns:
      - say: "Hey, this is such a mission now."
        expect: {act: ask_bothered}
      - say: "Ja."
        expect: {act: ask_problem}
      - say: "The taxi driver can't find me."
        expect: {act: ask_why}
      - say: "I'll miss the start of my shift."
        expect: {act: ask_solvable}
      - say: "Ja, for sure."
        expect: {act: ask_solution}
      - say: "Stand by the numbered pickup sign and send him the number."
        expect: {act: learned}
  - speaker: "Tyler"
    day: 2
    turns:
      - say: "my cab guy keeps driving round n round, he cant work out where i am"
        expect: {act: suggest, matches: "sign"}
      - say: "cheers thx"
        expect: {act: welcome}
  - speaker: "Fatima"
    day: 3
    turns:
      - say: "I cannot find my phone to call the taxi, I think I leave it in the shop."
        expect: {not_act: suggest, not_matches: "sign"}
expect_knowledge:
  - {problem: "taxi driver can't find me", cause: "miss the start of my shift", solution: "stand by the numbered pickup sign"}
