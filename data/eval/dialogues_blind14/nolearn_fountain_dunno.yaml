name: "blind14 fountain at night: a 'dunno', then wandering off, teaches nothing"
description: >-
  Written blind on 2026-12-24. Shannon's little lad has dropped his toy car in the
  fountain; asked why that is a problem she says "dunno, it just is", then spots the
  night-time cleaners draining the fountain, takes Alfie to watch and says goodbye.
  No cause and no solution were given, so nothing may be learned.
sessions:
  - speaker: Shannon
    day: 1
    turns:
      - say: "Ugh, typical."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My little lad's dropped his toy car in the fountain."
        expect: {act: ask_why}
      - say: "Dunno, it just is."
        expect: {not_act: learned}
      - say: "Ooh look, they're draining it for the cleaning. Come on Alfie, let's go and watch. Bye!"
        expect: {act: goodbye, not_act: learned}
expect_no_knowledge:
  - {cause: "dunno"}
  - {cause: "it just is"}
  - {solution: "go and watch"}
