name: Priya's phone dies; Tom's mobile battery is flat on a later day
sessions:
  - speaker: Priya
    turns:
      - say: Ugh, my phone's dead.
        expect: {act: ask_why}
      - say: cant call my husband to come and pick me up
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: Charge it at the charging lockers by the food court.
        expect: {act: learned}
  - speaker: Tom
    day: 2
    turns:
      - say: Oh no, my mobile's battery has run out.
        expect: {act: suggest, matches: "charg"}
      - say: Brilliant, thanks!
        expect: {act: welcome}
