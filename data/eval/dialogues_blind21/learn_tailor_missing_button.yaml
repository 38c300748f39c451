# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Gaz teaches about button come off my shirt at the tailor, Abdi benefits"
description: "Setting: tailor. Teacher Gaz (shift worker on a break) on day 1; Abdi (Somali learner of English) states the same problem in other words on day 2; Mei (Hong Kong English) on day 3 is a near miss: a different fastening (zip) broken."
sessions:
  - speaker: "Gaz"
    turns:
      - say: "Typical, just typical."
        expect: {act: ask_bothered}
      - say: "Yeah, sort of."
        expect: {act: ask_problem}
      - say: "A button's come off my work shirt."
        expect: {act: ask_why}
      - say: "I'll look a right scruff on my shift."
        expect: {act: ask_solvable}
      - say: "Yeah."
        expect: {act: ask_solution}
      - say: "Ask the tailor to sew it back on, it only takes five minutes."
        expect: {act: learned}
  - speaker: "Abdi"
    day: 2
    turns:
      - say: "My shirt is losing one button, it fall down just now."
        expect: {act: suggest, matches: "sew"}
      - say: "Thank you, thank you."
        expect: {act: welcome}
  - speaker: "Mei"
    day: 3
    turns:
      - say: "The zip on my jacket is broken, cannot close it."
        expect: {not_act: suggest, not_matches: "sew"}
expect_knowledge:
  - {problem: "button come off my shirt", cause: "look scruffy on my shift", solution: "ask the tailor to sew it back on"}
