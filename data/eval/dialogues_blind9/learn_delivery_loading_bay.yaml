name: "Delivery driver: finding the loading bay"
description: >-
  Blind9 learning suite. Wayne teaches problem, cause and solution on day 1 in the order of
  the background's example; Agnieszka states the same problem in other words on day 2 and must get
  the suggestion; Lee has a near miss on day 3 and must not.
sessions:
  - speaker: Wayne
    day: 1
    turns:
      - say: "so annoying this"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "I can't find the loading bay."
        expect: {act: ask_why}
      - say: "I'll miss my delivery slot"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By following the blue signs from the north roundabout."
        expect: {act: learned}
  - speaker: Agnieszka
    day: 2
    turns:
      - say: "been round this place three times and still cant find where to unload the van"
        expect: {act: suggest, matches: "blue sign"}
      - say: "thanks"
        expect: {act: welcome}
  - speaker: Lee
    day: 3
    turns:
      - say: "I can't find the staff toilets"
        expect: {not_act: suggest}
