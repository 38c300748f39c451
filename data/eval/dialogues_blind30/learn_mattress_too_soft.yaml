# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "An elderly man who over-explains teaches a firm topper for a soft mattress; an Albanian learner benefits"
description: "Setting: bed and mattress shop. Day 1 Harold (elderly man who over-explains) teaches, in the pattern of the background's first conversation: problem 'mattress too soft', cause 'wake up with a stiff back', solution 'put a firm topper on it'. Day 2 Arben (Albanian learner) states the same problem in other words and must get the suggestion. Day 3 Linda (shopper) has a near miss (the opposite: too hard) and must not get it."
sessions:
  - speaker: "Harold"
    day: 1
    turns:
      - say: "Well now, I'll tell you, it's been a very trying sort of a week, one way and another."
        expect: {act: ask_bothered}
      - say: "Yes, as a matter of fact there is, since you ask."
        expect: {act: ask_problem}
      - say: "The mattress we bought in the spring, which was a lot of money, I might add, is far too soft."
        expect: {act: ask_why}
      - say: "I wake up every morning with a stiff back, and it takes me till dinner time to get going."
        expect: {act: ask_solvable}
      - say: "Oh, I should think so, yes."
        expect: {act: ask_solution}
      - say: "My daughter told me to put a firm topper on it, and do you know, that did the trick."
        expect: {act: learned}
  - speaker: "Arben"
    day: 2
    turns:
      - say: "My bed mattress is so soft, I sink inside it like in a cloud."
        expect: {act: suggest, matches: "topper"}
      - say: "Faleminderit, thank you."
        expect: {act: welcome}
  - speaker: "Linda"
    day: 3
    turns:
      - say: "My mattress is rock hard, my hips ache every morning."
        expect: {not_act: suggest, not_matches: "topper"}
expect_knowledge:
  - {problem: "mattress too soft", cause: "wake up with a stiff back", solution: "put a firm topper on it"}
