name: "blind16: Fiona teaches the hand wash station for reindeer-smelling hands, Dwayne benefits, Aoife's cold hands are different"
description: >
  Reindeer petting visit. Day 1 Fiona (Scottish) says her hands smell of reindeer, her sandwiches
  will taste of it, and the hand wash station next to the pen sorts it. Day 2 Dwayne (American)
  says his hands reek after petting the reindeer. Day 3 Aoife's hands are freezing after standing
  at the pen, which washing does not fix.
sessions:
  - speaker: Fiona
    day: 1
    turns:
      - say: "Och, that's just horrible."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My hands smell of reindeer."
        expect: {act: ask_why}
      - say: "My sandwiches will taste of it."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By using the hand wash station next to the pen."
        expect: {act: learned}
  - speaker: Dwayne
    day: 2
    turns:
      - say: "Ugh, my hands totally reek after petting the reindeer."
        expect: {act: suggest, matches: "wash"}
      - say: "Thanks, man."
        expect: {act: welcome}
  - speaker: Aoife
    day: 3
    turns:
      - say: "My hands are freezing after standing at the reindeer pen."
        expect: {not_act: suggest, not_matches: "wash"}
expect_knowledge:
  - {solution: "using the hand wash station next to the pen"}
