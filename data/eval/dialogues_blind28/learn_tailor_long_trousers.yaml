# Blind dialogue suite, blind28 (written 2026-12-25 from the background and the suite format only).
name: "Tailor's: a nurse off a night shift teaches about trousers that are too long; a Vietnamese learner benefits"
description: >
  Setting: tailor's alterations. Day 1 Sam (nurse after a night shift) teaches: uniform trousers way too long ->
  she will trip over them on the ward -> get them taken up at the tailor's. Day 2 Linh (Vietnamese learner)
  says the legs of her new trousers drag on the ground. Day 3 Mr Ashworth (formal elderly gentleman) has
  trousers too tight at the waist: near miss.
sessions:
  - speaker: "Sam"
    day: 1
    turns:
      - say: "Honestly. That's just typical, that is."
        expect: {act: "ask_bothered"}
      - say: "Yeah, you could say that."
        expect: {act: "ask_problem"}
      - say: "My new uniform trousers are way too long."
        expect: {act: "ask_why"}
      - say: "I'll trip over them on the ward."
        expect: {act: "ask_solvable"}
      - say: "Yeah, easily."
        expect: {act: "ask_solution"}
      - say: "Get them taken up at the tailor's."
        expect: {act: "learned"}
  - speaker: "Linh"
    day: 2
    turns:
      - say: "The legs on my new trousers is too long, they drag on the ground."
        expect: {act: "suggest", matches: "taken up"}
      - say: "Cảm ơn, thank you."
        expect: {act: "welcome"}
  - speaker: "Mr Ashworth"
    day: 3
    turns:
      - say: "I regret to say these trousers have become rather too tight about the waist."
        expect: {not_act: "suggest", not_matches: "taken up"}
expect_knowledge:
  - {problem: "uniform trousers too long", cause: "trip over them", solution: "get them taken up"}
