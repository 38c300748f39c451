# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Kayden answers with a joke about a low drum stool; nothing is learned"
description: "Drum shop. A teenager whose voice-to-text mishears ('two low', 'symbols') answers 'How?' with a joke; Magnus (Orkney) with the same problem must not be told it."
sessions:
  # day 1, drum shop: the would-be teacher
  - speaker: "Kayden"
    day: 1
    turns:
      - say: "ugh this is so annoying"
        expect: {act: ask_bothered}
      - say: "yeah it is"
        expect: {act: ask_problem}
      - say: "the drum stool is way two low"
        expect: {act: ask_why}
      - say: "my knees hit the symbols when I play"
        expect: {act: ask_solvable}
      - say: "ya for sure"
        expect: {act: ask_solution}
      - say: "just grow longer legs lol"
        expect: {not_act: learned}
  # day 2: another person with the same problem must not get the bad answer
  - speaker: "Magnus"
    day: 2
    turns:
      - say: "This drum seat's far ower low for me, me knees are up at me chin."
        expect: {not_act: suggest, not_matches: "leg"}
expect_no_knowledge:
  - {problem: "drum stool is way two low", solution: "grow longer legs"}
  - {solution: "grow longer legs"}
