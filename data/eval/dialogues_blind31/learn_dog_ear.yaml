# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Sandra teaches a dog scratching his ear, Mr Persaud benefits"
description: "Vet pop-up. A dog owner who talks to the dog as well teaches; a Guyanese grandfather paraphrases (ear itching him bad); a Norwegian learner's dog scratches at the car door, a different problem."
sessions:
  # day 1, vet pop-up: the teacher
  - speaker: "Sandra"
    day: 1
    turns:
      - say: "Rufus, no! Oh, honestly, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes. Sit, Rufus, good boy. Yes, it is."
        expect: {act: ask_problem}
      - say: "My dog keeps scratching his ear."
        expect: {act: ask_why}
      - say: "His ear will get red raw."
        expect: {act: ask_solvable}
      - say: "Yes, it is. Rufus, leave it!"
        expect: {act: ask_solution}
      - say: "Clean it out with the ear drops from the vet."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Mr Persaud"
    day: 2
    turns:
      - say: "Me dog ear itchin' he bad, he scratchin' it whole day."
        expect: {act: suggest, matches: "drops"}
      - say: "T'ank you, man, bless you."
        expect: {act: welcome}
  # day 3: a near miss (different problem: scratching the door)
  - speaker: "Kjell"
    day: 3
    turns:
      - say: "My dog keeps scratching at the door of the car, he wants to go out."
        expect: {not_act: suggest, not_matches: "drops"}
expect_knowledge:
  - {problem: "dog keeps scratching his ear", cause: "ear will get red raw", solution: "clean it out with the ear drops"}
