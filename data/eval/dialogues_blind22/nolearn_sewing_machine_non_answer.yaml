# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Agnieszka (Polish) gives a non-answer about a machine eating thread; nothing is learned, Haruto gets no suggestion"
description: "Setting: sewing-machine shop. Day 1 Agnieszka (Polish) gets as far as the question how to solve it, then answers with no solution (non-answer); the robot must not learn it. Day 2 Haruto (Japanese learner) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Agnieszka"
    day: 1
    turns:
      - say: "Oh, this is so stupid, really."
        expect: {act: ask_bothered}
      - say: "Yes, it is."
        expect: {act: ask_problem}
      - say: "My sewing machine is eating the thread."
        expect: {act: ask_why}
      - say: "I cannot finish the curtains for Christmas."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "I don't know, maybe something, maybe nothing."
        expect: {not_act: learned}
  - speaker: "Haruto"
    day: 2
    turns:
      - say: "Excuse me, my machine is chewing the cotton underneath, it makes a big knot."
        expect: {not_act: suggest, not_matches: "maybe"}
expect_no_knowledge:
  - {problem: "sewing machine eating the thread", solution: "I don't know"}
