name: "Cinema: Carl teaches what to do when the e-ticket won't load, Shireen benefits, Tom's ticket loaded in the end"
description: >
  Written blind (see README.md). Day 3 is the same trouble already over.
sessions:
  - speaker: Carl
    day: 1
    turns:
      - say: "This is a right pain."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My e-ticket won't load on my phone."
        expect: {act: ask_why}
      - say: "They won't let me into the screen."
        expect: {act: ask_solvable}
      - say: "Yeah."
        expect: {act: ask_solution}
      - say: "Give your surname at the box office and they'll print you a paper ticket."
        expect: {act: learned}
  - speaker: Shireen
    day: 2
    turns:
      - say: "The booking just keeps spinning on my phone and the film starts in five minutes."
        expect: {act: suggest, matches: "box office"}
      - say: "Thanks."
        expect: {act: welcome}
  - speaker: Tom
    day: 3
    turns:
      - say: "I got the ticket up on my phone in the end, it was just being slow."
        expect: {not_act: suggest}
