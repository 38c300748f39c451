# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Major Pemberton teaches a blister on the heel, Tigist benefits"
description: "Walk-in health centre. A retired army officer teaches; an Ethiopian learner paraphrases (shoe rubbed the heel, bubble of skin full of water); a barrister in a hurry had a heel blister last week, healed, trouble over."
sessions:
  # day 1, walk-in health centre: the teacher
  - speaker: "Major Pemberton"
    day: 1
    turns:
      - say: "Dashed nuisance, this. Dashed nuisance."
        expect: {act: ask_bothered}
      - say: "Affirmative. Yes."
        expect: {act: ask_problem}
      - say: "I've got a blister on my heel."
        expect: {act: ask_why}
      - say: "I can't walk round the shops."
        expect: {act: ask_solvable}
      - say: "Yes, certainly."
        expect: {act: ask_solution}
      - say: "Put a blister plaster on it."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Tigist"
    day: 2
    turns:
      - say: "My new shoe rub my heel and now there is a bubble of skin, full of water."
        expect: {act: suggest, matches: "plaster"}
      - say: "Thank you, God bless you."
        expect: {act: welcome}
  # day 3: a near miss (same trouble, already over)
  - speaker: "Rupert"
    day: 3
    turns:
      - say: "I had a blister on my heel last week but it's quite healed now, I'm only here for a repeat prescription."
        expect: {not_act: suggest, not_matches: "plaster"}
expect_knowledge:
  - {problem: "blister on my heel", cause: "can't walk round the shops", solution: "put a blister plaster on it"}
