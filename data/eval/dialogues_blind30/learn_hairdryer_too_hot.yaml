# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A Leicester grandmother teaches the cool setting for a scalding hairdryer; a Dutch learner benefits"
description: "Setting: hair salon. Day 1 Maureen (Leicester grandmother) teaches, in the pattern of the background's first conversation: problem 'hairdryer scalding my head', cause 'burnt scalp', solution 'switch it to the cool setting'. Day 2 Femke (Dutch learner) states the same problem in other words and must get the suggestion. Day 3 Kayleigh (client) has a near miss (different trouble with the same hairdryer (noise)) and must not get it."
sessions:
  - speaker: "Maureen"
    day: 1
    turns:
      - say: "Ooh, it's a right palaver this, duck."
        expect: {act: ask_bothered}
      - say: "It is, yeah."
        expect: {act: ask_problem}
      - say: "The hairdryer's scalding my head."
        expect: {act: ask_why}
      - say: "I'll end up with a burnt scalp for Christmas."
        expect: {act: ask_solvable}
      - say: "Course it can, duck."
        expect: {act: ask_solution}
      - say: "Ask the girl to switch it to the cool setting."
        expect: {act: learned}
  - speaker: "Femke"
    day: 2
    turns:
      - say: "This hair dryer is much too warm on my head, it hurts."
        expect: {act: suggest, matches: "cool"}
      - say: "Dank je wel, thank you!"
        expect: {act: welcome}
  - speaker: "Kayleigh"
    day: 3
    turns:
      - say: "The hairdryer's that loud I can't hear a word the stylist's saying."
        expect: {not_act: suggest, not_matches: "cool"}
expect_knowledge:
  - {problem: "hairdryer scalding my head", cause: "burnt scalp", solution: "switch it to the cool setting"}
