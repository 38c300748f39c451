# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Madison teaches a charging cable stuck in the car, Ellie benefits"
description: "Electric-car charging bays in the car park. A Californian teaches; a very anxious first-time driver paraphrases (plug stuck, won't let go); a retired army officer's cable was stuck earlier but came free, trouble over."
sessions:
  # day 1, electric-car charging bays: the teacher
  - speaker: "Madison"
    day: 1
    turns:
      - say: "Ugh, seriously? This is so lame."
        expect: {act: ask_bothered}
      - say: "Yeah, totally."
        expect: {act: ask_problem}
      - say: "The charging cable won't come out of my car."
        expect: {act: ask_why}
      - say: "I can't leave to pick up my kids."
        expect: {act: ask_solvable}
      - say: "Yeah, for sure."
        expect: {act: ask_solution}
      - say: "Press the unlock button on the key fob twice."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Ellie"
    day: 2
    turns:
      - say: "Sorry, sorry, I'm new at this, the charger plug is stuck in my car and it just won't let go, on Christmas Day of all days."
        expect: {act: suggest, matches: "fob"}
      - say: "Oh thank you, thank you so much."
        expect: {act: welcome}
  # day 3: a near miss (same trouble, already over)
  - speaker: "Colonel Hargreaves"
    day: 3
    turns:
      - say: "The cable jammed in my car earlier but it came free on its own, so all's well."
        expect: {not_act: suggest, not_matches: "fob"}
expect_knowledge:
  - {problem: "charging cable won't come out of my car", cause: "can't leave to pick up my kids", solution: "press the unlock button on the key fob"}
