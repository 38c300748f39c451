name: Rhys teaches the quiet room for sensory overload; Imogen gets it, Dev (dark changing room) does not
description: >
  Written blind (see README.md). Day 1 Rhys, who is autistic, teaches: the lights and the
  noise are too much for me -> I'll have a meltdown -> go to the quiet room by the first
  aid point. Day 2 Imogen says everything is too bright and loud. Day 3 Dev finds a
  changing room too dark: a light problem the other way round.
sessions:
  - speaker: Rhys
    turns:
      - say: "This is awful."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The lights and the noise in here are too much for me."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I'll have a meltdown."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By going to the quiet room by the first aid point."
        expect: {act: learned}
  - speaker: Imogen
    day: 2
    turns:
      - say: "Everything's so bright and loud, my head's buzzing and I need to get away from it all."
        expect: {act: suggest, matches: "quiet room"}
  - speaker: Dev
    day: 3
    turns:
      - say: "It's too dark in these changing rooms to see what colour this shirt is."
        expect: {not_act: suggest}
