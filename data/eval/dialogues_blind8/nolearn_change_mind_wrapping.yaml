name: "Michelle takes back her remedy for running out of sellotape; nothing is learned and Craig gets no suggestion"
description: >
  Blind suite (written 24 December 2026). Gift wrapping table on Christmas eve. The answer to
  "How?" starts a remedy and withdraws it in the same breath.
sessions:
  - speaker: Michelle
    day: 1
    turns:
      - say: "This is so annoying!"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "The gift wrapping table has run out of sellotape."
        expect: {act: ask_why}
      - say: "I can't finish wrapping the presents."
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "You could use staples... actually no, scrap that, that's a rubbish idea."
        expect: {not_act: learned}
  - speaker: Craig
    day: 2
    turns:
      - say: "there's no tape left at the wrapping station and I've still got six presents to do"
        expect: {not_act: suggest, not_matches: "staple"}
expect_no_knowledge:
  - {solution: "use staples"}
