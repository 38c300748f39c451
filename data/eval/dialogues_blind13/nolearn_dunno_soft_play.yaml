name: "Kids' soft play: Grandad Jim names a problem but only ever says dunno; nothing is learned"
description: >
  Written blind (see README.md). A grandad on toddler duty names a problem
  but answers every follow-up with "dunno" and then gives up. Nothing may be
  learned, and Nisha, with the same trouble the next day, gets no suggestion.
sessions:
  - speaker: Jim
    day: 1
    turns:
      - say: "This is a nightmare."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The kids won't come out of the ball pit."
        expect: {act: ask_why}
      - say: "Dunno, it just is."
        expect: {not_act: learned}
      - say: "I dunno, love."
        expect: {not_act: learned}
      - say: "Never mind, forget it."
        expect: {not_act: learned}
  - speaker: Nisha
    day: 2
    turns:
      - say: "My two won't get out of the ball pit and we've got to go."
        expect: {not_act: suggest}
expect_no_knowledge:
  - {problem: "kids won't come out of the ball pit"}
