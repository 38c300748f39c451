# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Chloe teaches a sore arm after the flu jab, Rojin benefits"
description: "Flu jab clinic in the pharmacy. A student nurse teaches; a Kurdish learner paraphrases (aching where the needle went in); a Nepali learner is scared of the needle before the jab, a different problem."
sessions:
  # day 1, flu jab clinic in the pharmacy: the teacher
  - speaker: "Chloe"
    day: 1
    turns:
      - say: "Honestly, today of all days. So annoying."
        expect: {act: ask_bothered}
      - say: "Yeah, it is actually."
        expect: {act: ask_problem}
      - say: "My arm is really sore from the flu jab."
        expect: {act: ask_why}
      - say: "I can't lift my bag onto my shoulder."
        expect: {act: ask_solvable}
      - say: "Yes, definitely."
        expect: {act: ask_solution}
      - say: "Hold a cold pack on it for ten minutes."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Rojin"
    day: 2
    turns:
      - say: "After the injection my arm is aching very much, where the needle go in."
        expect: {act: suggest, matches: "cold pack"}
      - say: "Thank you, spas."
        expect: {act: welcome}
  # day 3: a near miss (different problem: fear before the jab)
  - speaker: "Bikash"
    day: 3
    turns:
      - say: "I am very scared of the needle, I have my flu jab in ten minutes."
        expect: {not_act: suggest, not_matches: "cold pack"}
expect_knowledge:
  - {problem: "arm is sore from the flu jab", cause: "can't lift my bag", solution: "hold a cold pack on it"}
