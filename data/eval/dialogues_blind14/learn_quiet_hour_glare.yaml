name: "blind14 sensory-friendly quiet hour: lights too bright, wear sunglasses"
description: >-
  Written blind on 2026-12-24. Helen, there for the quiet hour with her autistic
  teenage son, teaches that the lights are too bright for him and give him a
  headache, and that sunglasses help. On day 2 Gurpreet, a Punjabi-English speaker,
  says the glare is hurting her daughter's eyes and must be offered the sunglasses.
  On day 3 Dawn's son has lost his sunglasses, a different problem, and must not get
  a suggestion.
sessions:
  - speaker: Helen
    day: 1
    turns:
      - say: "Oh dear, this is so hard."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The lights in here are too bright for my son."
        expect: {act: ask_why}
      - say: "He gets a headache."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By wearing sunglasses."
        expect: {act: learned}
  - speaker: Gurpreet
    day: 2
    turns:
      - say: "The glare from these ceiling lights is really hurting my daughter's eyes, ji."
        expect: {act: suggest, matches: "sunglass"}
      - say: "Thank you."
        expect: {act: welcome}
  - speaker: Dawn
    day: 3
    turns:
      - say: "My son's lost his sunglasses somewhere on the top floor."
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "wear sunglasses"}
