# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Kev at the bowling alley teaches about rubbing shoes; Megan benefits; shoes already swapped are left alone"
description: >
  Kev (Scouse) teaches that bowling shoes rubbing his heel will give him a blister, and that sticking
  a plaster on the heel solves it. Next day Megan (Canadian) says the rental shoes are rubbing her
  foot raw and must be told about the plaster. On day 3 Dwayne's shoes were rubbing earlier but he
  swapped them and they're fine now: nothing may be suggested.
sessions:
  - speaker: Kev
    day: 1
    turns:
      - say: "Ah, this is doin' me head in."
        expect: {act: ask_bothered}
      - say: "Yeah, la."
        expect: {act: ask_problem}
      - say: "These bowling shoes are rubbing me heel."
        expect: {act: ask_why}
      - say: "I'll get a blister."
        expect: {act: ask_solvable}
      - say: "Yeah, easy."
        expect: {act: ask_solution}
      - say: "Stick a plaster on your heel."
        expect: {act: learned}
  - speaker: Megan
    day: 2
    turns:
      - say: "These rental shoes are rubbing the back of my foot raw."
        expect: {act: suggest, matches: "plaster"}
      - say: "Thanks, eh!"
        expect: {act: welcome}
  - speaker: Dwayne
    day: 3
    turns:
      - say: "The bowling shoes were rubbing earlier, but I swapped them for a bigger pair and they're fine now."
        expect: {not_act: suggest, not_matches: "plaster"}
expect_knowledge:
  - {problem: "bowling shoes are rubbing my heel", cause: "get a blister", solution: "stick a plaster on your heel"}
