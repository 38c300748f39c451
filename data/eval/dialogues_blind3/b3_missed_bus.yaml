name: Dan just missed his bus; Beth and her mum have missed theirs
sessions:
  - speaker: Dan
    turns:
      - say: Argh, I've just missed my bus.
        expect: {act: ask_why}
      - say: I'll be late picking my daughter up from school.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: Get a taxi from the rank at the north entrance.
        expect: {act: learned}
  - speaker: Beth
    day: 2
    turns:
      - say: We've missed our bus.
        expect: {act: suggest, matches: "taxi"}
      - say: Thanks.
        expect: {act: welcome}
