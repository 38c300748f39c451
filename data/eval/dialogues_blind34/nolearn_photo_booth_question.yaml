# Suite blind34 / nolearn_photo_booth_question
# Written BLIND on 2026-12-25 from /work/shared/background.md and docs/dialogue-suite-format.md only;
# no other file in the project was read and the robot was not run while writing it.
name: "blind34 photo booth: Siobhan answers How? with a question back, nothing is learned, Wing gets no such suggestion"
description: "Setting: the photo booth. Teacher: someone from Belfast, whose answer to How? is a question back. Day 2: a Cantonese speaker with the same problem."
sessions:
  - speaker: "Siobhan"
    day: 1
    turns:
      - say: "Ach, would you look at that."
        expect: {act: "ask_bothered"}
      - say: "Aye, there is surely."
        expect: {act: "ask_problem"}
      - say: "The photo booth keeps making our eyes red."
        expect: {act: "ask_why"}
      - say: "The pictures look like we're possessed."
        expect: {act: "ask_solvable"}
      - say: "Aye, I'd say so."
        expect: {act: "ask_solution"}
      - say: "How would I know? What do you think I should do?"
        expect: {not_act: "learned"}
  - speaker: "Wing"
    day: 2
    turns:
      - say: "All my photo in the booth got the red eye"
        expect: {not_act: "suggest", not_matches: "how would I know|what do you think"}
expect_no_knowledge:
  - {problem: "photo booth makes our eyes red", solution: "how would I know"}
  - {solution: "how would I know"}
  - {solution: "what do you think I should do"}
