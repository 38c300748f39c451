# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Ciara teaches a spare battery for a flat RC car, Alejandro benefits
description: >
  Remote-control car track. Day 1 a Belfast teenager teaches that her RC car's battery is flat,
  so it won't go round the track, and that you swap in a spare battery. Day 2 a Mexican
  speaker says the battery of his little racing car "is empty". Day 3 a lorry driver on his
  break says his lad's RC car battery WAS flat but is charged now: trouble over.
sessions:
  - speaker: Ciara
    day: 1
    turns:
      - say: "Ach, this is wile annoyin', so it is."
        expect: {act: ask_bothered}
      - say: "Aye, it is."
        expect: {act: ask_problem}
      - say: "My remote-control car's battery is flat."
        expect: {act: ask_why}
      - say: "It won't go round the track."
        expect: {act: ask_solvable}
      - say: "Aye, course it is."
        expect: {act: ask_solution}
      - say: "Just swap in a spare battery."
        expect: {act: learned}
  - speaker: Alejandro
    day: 2
    turns:
      - say: "The battery of my little racing car is empty, it has no more power."
        expect: {act: suggest, matches: "spare"}
      - say: "Gracias, thank you!"
        expect: {act: welcome}
  - speaker: Keith
    day: 3
    turns:
      - say: "Our lad's RC car battery was flat earlier but it's been on charge in me cab, it's right as rain now."
        expect: {not_act: suggest, not_matches: "spare"}
expect_knowledge:
  - {problem: "remote-control car battery is flat", cause: "won't go round the track", solution: "swap in a spare battery"}
