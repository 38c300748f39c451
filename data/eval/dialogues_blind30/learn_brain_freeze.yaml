# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A Hull docker teaches the tongue trick for brain freeze; a Korean learner benefits"
description: "Setting: ice cream parlour. Day 1 Terry (Hull docker) teaches, in the pattern of the background's first conversation: problem 'brain freeze', cause 'head pounding', solution 'press your tongue on the roof of your mouth'. Day 2 Ji-woo (Korean learner) states the same problem in other words and must get the suggestion. Day 3 Bev (shopper) has a near miss (the same trouble, already over) and must not get it."
sessions:
  - speaker: "Terry"
    day: 1
    turns:
      - say: "Ah, flamin' 'eck."
        expect: {act: ask_bothered}
      - say: "Aye, go on."
        expect: {act: ask_problem}
      - say: "I've got brain freeze off this ice cream."
        expect: {act: ask_why}
      - say: "Me head's pounding like a hammer."
        expect: {act: ask_solvable}
      - say: "Yeah, easy done."
        expect: {act: ask_solution}
      - say: "Press your tongue flat on the roof of your mouth till it warms up."
        expect: {act: learned}
  - speaker: "Ji-woo"
    day: 2
    turns:
      - say: "I eat ice cream too fast and now my head is hurting so cold."
        expect: {act: suggest, matches: "tongue|roof of (your|the) mouth"}
      - say: "Thank you, kamsahamnida."
        expect: {act: welcome}
  - speaker: "Bev"
    day: 3
    turns:
      - say: "I had brain freeze a minute ago but it's gone off now."
        expect: {not_act: suggest, not_matches: "tongue|roof of (your|the) mouth"}
expect_knowledge:
  - {problem: "brain freeze", cause: "head pounding", solution: "press your tongue on the roof of your mouth"}
