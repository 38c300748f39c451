# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Keron teaches dropping the seat post of a too-high unicycle; Aisyah gets it; a flat tyre does not"
description: >
  Juggling and circus-skills workshop. A Trinidadian teaches that when the unicycle seat is too
  high he can't reach the pedals, and that one asks the instructor to drop the seat post. On
  day 2 a Malaysian speaker says the saddle is set too far up for her. On day 3 a Minnesotan's
  unicycle has a flat tyre, a near miss.
sessions:
  - speaker: Keron
    day: 1
    turns:
      - say: "Ay ay ay, this thing vex me, boy."
        expect: {act: ask_bothered}
      - say: "Yes, yes."
        expect: {act: ask_problem}
      - say: "The unicycle seat is too high."
        expect: {act: ask_why}
      - say: "I can't reach the pedals, man."
        expect: {act: ask_solvable}
      - say: "Yeah man, for sure."
        expect: {act: ask_solution}
      - say: "Ask the instructor to drop the seat post down."
        expect: {act: learned}
  - speaker: Aisyah
    day: 2
    turns:
      - say: "The saddle on this unicycle is set too far up for me lah."
        expect: {act: suggest, matches: "seat post"}
      - say: "Thank you ah, very helpful."
        expect: {act: welcome}
  - speaker: Brenda
    day: 3
    turns:
      - say: "Oh jeez, the tyre on this unicycle's gone totally flat."
        expect: {not_act: suggest, not_matches: "seat post"}
expect_knowledge:
  - {problem: "unicycle seat is too high", cause: "can't reach the pedals", solution: "ask the instructor to drop the seat post"}
