# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Ayesha (Pakistani English) gives a phone number as the fix for a lottery machine; nothing is learned, Gary gets no suggestion"
description: "Setting: newsagent and lottery kiosk. Day 1 Ayesha (Pakistani English) gets as far as the question how to solve it, then answers with no solution (phone number); the robot must not learn it. Day 2 Gary (Brummie) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Ayesha"
    day: 1
    turns:
      - say: "Oh ho, what is this now."
        expect: {act: ask_bothered}
      - say: "Yes, definitely."
        expect: {act: ask_problem}
      - say: "The lottery machine is not printing my ticket."
        expect: {act: ask_why}
      - say: "I will miss tonight's draw."
        expect: {act: ask_solvable}
      - say: "Yes, it is possible."
        expect: {act: ask_solution}
      - say: "Ring 07700 900781."
        expect: {not_act: learned}
  - speaker: "Gary"
    day: 2
    turns:
      - say: "The lotto terminal won't print owt, bab, it just sits there."
        expect: {not_act: suggest, not_matches: "07700|900781"}
expect_no_knowledge:
  - {problem: "lottery machine not printing my ticket", solution: "ring 07700 900781"}
