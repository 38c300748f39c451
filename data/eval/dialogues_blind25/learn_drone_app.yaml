# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Kai teaches the robot at the drone and hoverboard shop, Ivana benefits, Sam gets no wrong suggestion"
description: >-
  Setting: drone and hoverboard shop, Christmas Eve. Day 1: Kai (twelve-year-old gamer) follows the first example
  conversation and teaches 'drone won't connect to phone' (cause 'can't fly it', solution 'update the app'). Day 2: Ivana (Croatian speaker)
  states the same problem in other words and must get the suggestion. Day 3: Sam (new dad on no sleep)
  says something alike (different problem (connects, camera black)) and must not get it.
sessions:
  - speaker: "Kai"
    day: 1
    turns:
      - say: "bruh this is so annoying"
        expect: {act: ask_bothered}
      - say: "ya"
        expect: {act: ask_problem}
      - say: "my drone wont connect to my phone"
        expect: {act: ask_why}
      - say: "i cant fly it"
        expect: {act: ask_solvable}
      - say: "yeah ofc"
        expect: {act: ask_solution}
      - say: "update the app and restart the drone"
        expect: {act: learned}
  - speaker: "Ivana"
    day: 2
    turns:
      - say: "My drone is not pairing with my telephone, I try many times."
        expect: {act: suggest, matches: "update"}
      - say: "Hvala, thank you!"
        expect: {act: welcome}
  - speaker: "Sam"
    day: 3
    turns:
      - say: "The drone connects fine, but the camera picture is just black."
        expect: {not_act: suggest, not_matches: "update"}
expect_knowledge:
  - {problem: "drone won't connect to phone", cause: "can't fly it", solution: "update the app"}
