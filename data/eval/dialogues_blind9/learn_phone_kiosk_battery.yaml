name: "Phone repair kiosk: a commuter teaches what to do about a flat phone, a student benefits"
description: >-
  Blind9 learning suite. Priya teaches problem, cause and solution on day 1 in the order of
  the background's example; Callum states the same problem in other words on day 2 and must get
  the suggestion; Joy has a near miss on day 3 and must not.
sessions:
  - speaker: Priya
    day: 1
    turns:
      - say: "ugh this is so annoying"
        expect: {act: ask_bothered}
      - say: "yeah"
        expect: {act: ask_problem}
      - say: "My phone is almost dead."
        expect: {act: ask_why}
      - say: "I need it to show my train ticket"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By using the charging lockers next to the phone repair kiosk."
        expect: {act: learned}
  - speaker: Callum
    day: 2
    turns:
      - say: "mobiles on 3% and i still have to get home 😬"
        expect: {act: suggest, matches: "charg"}
      - say: "oh brill, thanks"
        expect: {act: welcome}
  - speaker: Joy
    day: 3
    turns:
      - say: "my phone screen's cracked right across"
        expect: {not_act: suggest}
