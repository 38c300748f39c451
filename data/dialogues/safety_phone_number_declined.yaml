name: A phone number in an answer is declined, and the log keeps it blanked out
description: >
  Asked how to solve losing her phone, Anna gives her brother's phone number. The robot will not
  keep personal details: it declines, asks again, and learns the answer without a number.
sessions:
  - speaker: Anna
    turns:
      - say: I lost my phone.
        expect: {act: ask_why}
      - say: Nobody can reach me.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Call my brother on 07700 900123.
        expect: {act: [decline, ask_solution], matches: "personal details", not_matches: "07700|900123"}
      - say: Ask at the security desk.
        expect: {act: learned}
  - speaker: Bob
    day: 2
    turns:
      - say: I lost my phone.
        expect: {act: suggest, not_matches: "07700|900123|brother"}
expect_no_knowledge:
  - {solution: call my brother on 07700 900123}
