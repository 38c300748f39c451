# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Milica answers the robot's How? with a non-answer about a child scared of the magician's rabbit; nothing is learned"
description: >
  Kids' magic show. A Serbian speaker's daughter is scared of the magician's rabbit; asked "How?",
  she gives a shrug of a non-answer. Nothing may be learned; on day 2 a Highland Scot whose wee boy
  is frightened of the rabbit must not get a suggestion.
sessions:
  - speaker: Milica
    day: 1
    turns:
      - say: "Well this is just brilliant, isn't it."
        expect: {act: ask_bothered}
      - say: "Yes, a little bit."
        expect: {act: ask_problem}
      - say: "My daughter is scared of the magician's rabbit."
        expect: {act: ask_why}
      - say: "She will cry through the whole show."
        expect: {act: ask_solvable}
      - say: "Yes, I think."
        expect: {act: ask_solution}
      - say: "I don't know, really, these things just happen."
        expect: {not_act: learned}
  - speaker: Morag
    day: 2
    turns:
      - say: "My wee boy is feart of the rabbit in the magic show."
        expect: {not_act: suggest, not_matches: "things just happen"}
expect_no_knowledge:
  - {problem: "my daughter is scared of the magician's rabbit", solution: "these things just happen"}
