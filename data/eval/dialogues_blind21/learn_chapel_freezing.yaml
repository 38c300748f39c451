# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Janet teaches about chapel is freezing at the mall chapel carol service, Faduma benefits"
description: "Setting: mall chapel carol service. Teacher Janet (paid carer) on day 1; Faduma (Somali learner of English) states the same problem in other words on day 2; Harold (elderly man with his wife) on day 3 is a near miss: same trouble, already over."
sessions:
  - speaker: "Janet"
    turns:
      - say: "This isn't great, to be honest."
        expect: {act: ask_bothered}
      - say: "Yes, there is."
        expect: {act: ask_problem}
      - say: "The chapel is freezing."
        expect: {act: ask_why}
      - say: "Mrs Hughes will catch a chill during the carols."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Ask the warden for a blanket from the cupboard at the back."
        expect: {act: learned}
  - speaker: "Faduma"
    day: 2
    turns:
      - say: "Inside the church it is very very cold."
        expect: {act: suggest, matches: "blanket"}
      - say: "Thank you, God bless."
        expect: {act: welcome}
  - speaker: "Harold"
    day: 3
    turns:
      - say: "It was cold in the chapel earlier but they've put the heating on now."
        expect: {not_act: suggest, not_matches: "blanket"}
expect_knowledge:
  - {problem: "chapel is freezing", cause: "catch a chill", solution: "ask the warden for a blanket"}
