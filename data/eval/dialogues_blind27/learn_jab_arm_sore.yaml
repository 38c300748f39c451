# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Farhana learns about a sore arm after the travel jab, Milica benefits, Hetal's fear of the needle is different"
description: >
  Travel vaccination clinic. A Bangladeshi speaker teaches that an arm sore from the injection means
  she can't carry her shopping, solved with a cold pack from the chemist. A Serbian speaker's
  shoulder aches where she was jabbed; a Gujarati speaker is scared before her jab, a near miss.
sessions:
  - speaker: Farhana
    day: 1
    turns:
      - say: "Oof, this evening is not going well at all."
        expect: {act: ask_bothered}
      - say: "Yes, actually."
        expect: {act: ask_problem}
      - say: "My arm is very sore where I had the travel injection."
        expect: {act: ask_why}
      - say: "I cannot carry my shopping bags home."
        expect: {act: ask_solvable}
      - say: "Yes, it can."
        expect: {act: ask_solution}
      - say: "Put a cold pack on it, the chemist sells them."
        expect: {act: learned}
  - speaker: Milica
    day: 2
    turns:
      - say: "Where they gave me the jab, my shoulder is aching a lot."
        expect: {act: suggest, matches: "cold pack"}
      - say: "Thank you, hvala."
        expect: {act: welcome}
  - speaker: Hetal
    day: 3
    turns:
      - say: "I am very scared of the needle, my jab is in ten minutes only."
        expect: {not_act: suggest, not_matches: "cold pack"}
expect_knowledge:
  - {problem: "my arm is sore from the injection", cause: "cannot carry my shopping", solution: "put a cold pack on it"}
