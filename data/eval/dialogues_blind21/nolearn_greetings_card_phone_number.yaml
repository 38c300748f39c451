# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Sipho gives no real solution (phone number) for can't find a birthday card at the greetings card shop; nothing is learned"
description: "Setting: greetings card shop. Sipho (South African) runs the learning dialogue up to the question how to solve it, then answers with a phone number, which must not be learned. On day 2 Grace (pregnant woman) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Sipho"
    turns:
      - say: "Eish, man."
        expect: {act: ask_bothered}
      - say: "Ja, there is."
        expect: {act: ask_problem}
      - say: "I can't find a birthday card for my gran."
        expect: {act: ask_why}
      - say: "She'll think I forgot her birthday."
        expect: {act: ask_solvable}
      - say: "Ja."
        expect: {act: ask_solution}
      - say: "Ring me on 07700 900789 and I'll tell you later."
        expect: {not_act: learned}
  - speaker: "Grace"
    day: 2
    turns:
      - say: "There's no birthday cards for a grandma anywhere in this shop."
        expect: {not_act: suggest, not_matches: "07700|900789"}
expect_no_knowledge:
  - {problem: "can't find a birthday card", solution: "ring me on 07700 900789"}
