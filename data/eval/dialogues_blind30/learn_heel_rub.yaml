# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A postman teaches the heel-lock lacing for trainers that rub; a Hungarian learner benefits"
description: "Setting: running-shoe gait analysis. Day 1 Gary (postman) teaches, in the pattern of the background's first conversation: problem 'trainers rubbing my heel', cause 'blisters', solution 'lace them with a heel lock'. Day 2 Zsófia (Hungarian learner) states the same problem in other words and must get the suggestion. Day 3 Dev (runner) has a near miss (tight at the toes, not rubbing the heel) and must not get it."
sessions:
  - speaker: "Gary"
    day: 1
    turns:
      - say: "Honestly, I can't be doing with this."
        expect: {act: ask_bothered}
      - say: "Go on then, yeah."
        expect: {act: ask_problem}
      - say: "My new trainers are rubbing the back of my heel."
        expect: {act: ask_why}
      - say: "I'll be covered in blisters by the end of my round."
        expect: {act: ask_solvable}
      - say: "Oh aye, easy."
        expect: {act: ask_solution}
      - say: "Lace them through the top eyelet with a heel lock so your foot can't slide."
        expect: {act: learned}
  - speaker: "Zsófia"
    day: 2
    turns:
      - say: "These running shoes are chafing at the back of my foot."
        expect: {act: suggest, matches: "heel lock|eyelet"}
      - say: "Köszönöm, thank you!"
        expect: {act: welcome}
  - speaker: "Dev"
    day: 3
    turns:
      - say: "My trainers are squashing my toes at the front."
        expect: {not_act: suggest, not_matches: "heel lock|eyelet"}
expect_knowledge:
  - {problem: "trainers rubbing my heel", cause: "blisters", solution: "lace them with a heel lock"}
