# Blind dialogue suite, set 19 (written 2026-12-24 from the background and the suite format only).
name: "Dog-friendly café: thirsty guide dog, ask the staff for a water bowl"
description: "Helen (with her guide dog) teaches that her thirsty dog will get tired and can't work, and the staff have water bowls; Callum (Glasgow) has a thirsty dog; Nadia (deaf, typing) is thirsty herself, which is a different problem."
sessions:
  - speaker: Helen
    day: 1
    turns:
      - say: "Oh, that's not ideal."
        expect: {act: ask_bothered}
      - say: "Yes, a bit."
        expect: {act: ask_problem}
      - say: "My guide dog is thirsty."
        expect: {act: ask_why}
      - say: "She'll get tired and won't be able to work."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Ask the staff for a water bowl."
        expect: {act: learned}
  - speaker: Callum
    day: 2
    turns:
      - say: "Ma dog's pure thirsty, so he is."
        expect: {act: suggest, matches: "bowl"}
      - say: "Cheers pal."
        expect: {act: welcome}
  - speaker: Nadia
    day: 3
    turns:
      - say: "im deaf so typing sorry. i am really thirsty"
        expect: {not_act: suggest, not_matches: "bowl"}
expect_knowledge:
  - {problem: "guide dog is thirsty", cause: "get tired", solution: "ask the staff for a water bowl"}
