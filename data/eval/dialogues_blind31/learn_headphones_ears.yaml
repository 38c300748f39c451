# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Aino teaches sore ears from demo headphones, Jamie's squashed ears benefit"
description: "Headphone demo booth. Finnish learner teaches; a teenager whose voice-to-text mishears paraphrases (squashing, painful); a Glasgow pensioner's ringing ears are a different problem."
sessions:
  # day 1, headphone demo booth: the teacher
  - speaker: "Aino"
    day: 1
    turns:
      - say: "Voi ei. This is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes, a little bit, yes."
        expect: {act: ask_problem}
      - say: "These headphones hurt my ears."
        expect: {act: ask_why}
      - say: "I cannot listen long enough to choose a pair."
        expect: {act: ask_solvable}
      - say: "Yes, I believe so."
        expect: {act: ask_solution}
      - say: "By loosening the headband a little."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Jamie"
    day: 2
    turns:
      - say: "these head phones are squashing my ears there really painful"
        expect: {act: suggest, matches: "headband"}
      - say: "thank you sew much"
        expect: {act: welcome}
  # day 3: a near miss (different problem: ringing after loud sound)
  - speaker: "Morag"
    day: 3
    turns:
      - say: "Ma ears are ringin' efter that loud demo, hen."
        expect: {not_act: suggest, not_matches: "headband"}
expect_knowledge:
  - {problem: "headphones hurt my ears", cause: "cannot listen long enough", solution: "loosen the headband"}
