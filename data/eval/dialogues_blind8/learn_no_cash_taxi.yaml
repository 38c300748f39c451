name: "Dev teaches the robot about having no cash for a taxi; Sandra gets the suggestion; Gary's card is declined"
description: >
  Blind suite (written 24 December 2026). Taxi rank and bank branch. Day 2 says "not a single
  note in my purse"; day 3 is a declined card, where a cash machine will not help.
sessions:
  - speaker: Dev
    day: 1
    turns:
      - say: "Ugh, so annoying."
        expect: {act: ask_bothered}
      - say: "yep"
        expect: {act: ask_problem}
      - say: "I've got no cash on me."
        expect: {act: ask_why}
      - say: "I can't pay the taxi driver."
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "By using the cash machine inside the bank on the ground floor."
        expect: {act: learned}
  - speaker: Sandra
    day: 2
    turns:
      - say: "I haven't got a single note in my purse and the cabbie says it's cash only"
        expect: {act: suggest, matches: "cash machine|bank"}
      - say: "oh lovely, thanks"
        expect: {act: welcome}
  - speaker: Gary
    day: 3
    turns:
      - say: "my card keeps getting declined at the till, it's so embarrassing"
        expect: {not_act: suggest}
expect_knowledge:
  - {solution: "use the cash machine inside the bank on the ground floor"}
