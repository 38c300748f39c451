# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Marija teaches about a heel that came off, Donal benefits"
description: "Cobbler and shoe repair. A Maltese speaker teaches; a Cork hurler says the heel of his boot snapped off; a woman with aphasia has a sore heel from new shoes (a different trouble)."
sessions:
  - speaker: "Marija"
    day: 1
    turns:
      - say: "Ajma, what an evening, honestly."
        expect: {act: "ask_bothered"}
      - say: "Iva, yes."
        expect: {act: "ask_problem"}
      - say: "The heel has come off my shoe."
        expect: {act: "ask_why"}
      - say: "I will walk crooked and twist my ankle."
        expect: {act: "ask_solvable"}
      - say: "Yes, sure."
        expect: {act: "ask_solution"}
      - say: "Ask the cobbler to glue it back on while you wait."
        expect: {act: "learned"}
  - speaker: "Donal"
    day: 2
    turns:
      - say: "Ah lads, the heel of me boot is after snapping clean off."
        expect: {act: "suggest", matches: "glue"}
      - say: "Thanks a million, boy."
        expect: {act: "welcome"}
  - speaker: "Ruth"
    day: 3
    turns:
      - say: "Heel... sore. New shoes. Ow."
        expect: {not_act: "suggest", not_matches: "glue"}
expect_knowledge:
  - {problem: "heel has come off my shoe", cause: "twist my ankle", solution: "ask the cobbler to glue it back on"}
