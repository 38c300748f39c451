name: Kofi teaches a plaster for new shoes rubbing; Jade (texting style) gets it, Liam (shoes too big) does not
description: >
  Written blind (see README.md). Day 1 Kofi teaches: new running shoes rubbing my heel ->
  I'll get a blister -> put a plaster on it. Day 2 Jade types like a text message about
  new trainers digging in. Day 3 Liam's trainers are too big, a different problem.
sessions:
  - speaker: Kofi
    turns:
      - say: "Ugh, I've had enough of this."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My new running shoes are rubbing my heel."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll get a blister."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By putting a plaster on it."
        expect: {act: learned}
  - speaker: Jade
    day: 2
    turns:
      - say: "the back of my new trainers is diggin into my heel every step ugh"
        expect: {act: suggest, matches: "plaster"}
      - say: "thanks!!"
        expect: {act: welcome}
  - speaker: Liam
    day: 3
    turns:
      - say: "These trainers are too big, my feet slide about inside them."
        expect: {not_act: suggest}
