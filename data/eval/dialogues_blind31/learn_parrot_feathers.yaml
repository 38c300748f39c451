# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Senait teaches a parrot pulling out his feathers, Hamid benefits"
description: "Reptile and bird shop. An Eritrean learner teaches; a Sudanese learner paraphrases (plucking his own feathers); a Finnish learner's parrot is moulting, a different problem."
sessions:
  # day 1, reptile and bird shop: the teacher
  - speaker: "Senait"
    day: 1
    turns:
      - say: "Oh, this is so annoying for me."
        expect: {act: ask_bothered}
      - say: "Yes, very much."
        expect: {act: ask_problem}
      - say: "My parrot is pulling out his feathers."
        expect: {act: ask_why}
      - say: "He will get bald patches."
        expect: {act: ask_solvable}
      - say: "Yes, sure."
        expect: {act: ask_solution}
      - say: "Give him toys to chew so he stays busy."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Hamid"
    day: 2
    turns:
      - say: "My bird is plucking his own feathers, every day more."
        expect: {act: suggest, matches: "toy"}
      - say: "Shukran, thank you, brother."
        expect: {act: welcome}
  # day 3: a near miss (different problem: normal moult)
  - speaker: "Tuula"
    day: 3
    turns:
      - say: "My parrot is moulting, there are feathers all over the cage."
        expect: {not_act: suggest, not_matches: "toy"}
expect_knowledge:
  - {problem: "parrot is pulling out his feathers", cause: "get bald patches", solution: "give him toys to chew"}
