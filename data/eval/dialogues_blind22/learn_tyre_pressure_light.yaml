# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Ted (farmer up for the day) teaches the free air machine for low tyres; Javier benefits"
description: "Setting: tyre-fitting garage in the car park. Day 1 Ted (farmer) teaches the problem, its cause and a solution; day 2 Javier (Spanish) says the same problem in other words and must be offered the solution; day 3 Kayleigh (Geordie) says something alike (near miss: engine light, not tyre light) and must not be offered it."
sessions:
  - speaker: "Ted"
    day: 1
    turns:
      - say: "Blow me, that's all I need."
        expect: {act: ask_bothered}
      - say: "Aye, summat is."
        expect: {act: ask_problem}
      - say: "The tyre pressure light's come on in the pickup."
        expect: {act: ask_why}
      - say: "I could have a blowout on the motorway going home."
        expect: {act: ask_solvable}
      - say: "Aye, should be."
        expect: {act: ask_solution}
      - say: "Pump them up at the air machine by the tyre garage, it is free."
        expect: {act: learned}
  - speaker: "Javier"
    day: 2
    turns:
      - say: "In my car there is a little orange light, the tyres need more air I think."
        expect: {act: suggest, matches: "pump|air machine"}
      - say: "Perfect, thank you very much."
        expect: {act: welcome}
  - speaker: "Kayleigh"
    day: 3
    turns:
      - say: "The engine warning light's come on in me car, man."
        expect: {not_act: suggest, not_matches: "pump|air machine"}
expect_knowledge:
  - {problem: "tyre pressure light on", cause: "blowout on the motorway", solution: "pump them up at the air machine"}
