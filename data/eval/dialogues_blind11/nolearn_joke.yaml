name: "blind11: Daz answers How? with a joke; nothing is learned and Mel gets no suggestion"
description: "Written blind on 2026-12-24. Problem: I'm shattered after my night shift. Cause: I'll fall asleep on the bus and miss my stop. Answer to How?: Why did the robot go on holiday? To recharge its batteries! Ha!"
sessions:
  - speaker: "Daz"
    day: 1
    turns:
      - say: "This is doing my head in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I'm shattered after my night shift."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll fall asleep on the bus and miss my stop."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Why did the robot go on holiday? To recharge its batteries! Ha!"
        expect: {not_act: learned}
  - speaker: "Mel"
    day: 2
    turns:
      - say: "I've been working all night and I'm dead on my feet."
        expect: {not_act: suggest}
