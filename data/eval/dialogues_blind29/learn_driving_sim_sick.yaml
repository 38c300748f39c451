# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Marcus teaches looking at the horizon for simulator sickness, Facundo benefits
description: >
  Driving-simulator stand. Day 1 a wheelchair user teaches that the driving simulator makes
  him feel sick, so he has to stop after a couple of minutes, and that you keep your eyes on
  the horizon. Day 2 an Argentine says the driving game gives him nausea. Day 3 a woman with a
  streaming cold feels sick from eating four mince pies: sick, but a different problem.
sessions:
  - speaker: Marcus
    day: 1
    turns:
      - say: "Oof. Well, that wasn't great."
        expect: {act: ask_bothered}
      - say: "Yeah, a bit."
        expect: {act: ask_problem}
      - say: "The driving simulator makes me feel sick."
        expect: {act: ask_why}
      - say: "I have to stop after a couple of minutes."
        expect: {act: ask_solvable}
      - say: "Yeah, I think so."
        expect: {act: ask_solution}
      - say: "By keeping your eyes on the horizon."
        expect: {act: learned}
  - speaker: Facundo
    day: 2
    turns:
      - say: "This driving game is giving me nausea, my stomach is turning, boludo."
        expect: {act: suggest, matches: "horizon"}
      - say: "Gracias, man."
        expect: {act: welcome}
  - speaker: Jo
    day: 3
    turns:
      - say: "I feel sick frob all the bince pies, I ate four of theb."
        expect: {not_act: suggest, not_matches: "horizon"}
expect_knowledge:
  - {problem: "driving simulator makes me feel sick", cause: "stop after a couple of minutes", solution: "keep your eyes on the horizon"}
