name: A cancelled train, active and passive wording
sessions:
  - speaker: Niamh
    turns:
      - say: My train got cancelled.
        expect: {act: ask_why}
      - say: I can't get home
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: Take the replacement bus from outside the north entrance.
        expect: {act: learned}
  - speaker: Paul
    day: 2
    turns:
      - say: They've cancelled my train!
        expect: {act: suggest, matches: "replacement bus"}
      - say: Thanks a lot
        expect: {act: welcome}
