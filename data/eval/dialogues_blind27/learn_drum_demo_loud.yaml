# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Reg learns about the loud drum demo, Matej benefits, Milica's quiet violin is the opposite"
description: >
  Musical instrument demo. A pensioner with a hearing aid teaches that the drums are too loud and
  make his hearing aid screech, solved with foam earplugs from the counter. A Slovak learner finds
  the drumming too noisy for his ears; a Serbian speaker can't hear the violin, the opposite trouble.
sessions:
  - speaker: Reg
    day: 1
    turns:
      - say: "Oh, for goodness' sake."
        expect: {act: ask_bothered}
      - say: "Pardon? Oh, yes, yes there is."
        expect: {act: ask_problem}
      - say: "The drums at the demo are far too loud."
        expect: {act: ask_why}
      - say: "It makes my hearing aid screech in my ear."
        expect: {act: ask_solvable}
      - say: "Yes, I should think so."
        expect: {act: ask_solution}
      - say: "Ask at the counter for some foam earplugs."
        expect: {act: learned}
  - speaker: Matej
    day: 2
    turns:
      - say: "The drumming is terribly noisy, it is too much for my ears."
        expect: {act: suggest, matches: "earplug"}
      - say: "Thank you very much."
        expect: {act: welcome}
  - speaker: Milica
    day: 3
    turns:
      - say: "I can't hear the violin at all over all the people talking."
        expect: {not_act: suggest, not_matches: "earplug"}
expect_knowledge:
  - {problem: "the drums are too loud", cause: "hearing aid screech", solution: "ask for foam earplugs"}
