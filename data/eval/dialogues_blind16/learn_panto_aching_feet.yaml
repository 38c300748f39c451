name: "blind16: Shirley teaches a folding stool for aching feet in the panto queue, Kwame benefits, Liz's feet already rested"
description: >
  Pantomime queue. Day 1 Shirley (Yorkshire) has aching feet from standing in the queue, will be
  too sore to enjoy the show, and says to borrow a folding stool from the box office. Day 2 Kwame
  (Ghanaian English) says the same in his words. Day 3 Liz's feet ached but she is sitting now:
  the trouble is over.
sessions:
  - speaker: Shirley
    day: 1
    turns:
      - say: "Eeh, this is a right carry-on."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My feet are aching from standing in this queue."
        expect: {act: ask_why}
      - say: "I'll be too sore to enjoy the show."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By borrowing a folding stool from the box office."
        expect: {act: learned}
  - speaker: Kwame
    day: 2
    turns:
      - say: "Please, my feet are paining me, we have been standing in this panto queue for long."
        expect: {act: suggest, matches: "stool"}
      - say: "Thank you very much."
        expect: {act: welcome}
  - speaker: Liz
    day: 3
    turns:
      - say: "My feet were aching in the queue earlier but we've got our seats now, all good."
        expect: {not_act: suggest, not_matches: "stool"}
expect_knowledge:
  - {solution: "borrowing a folding stool from the box office"}
