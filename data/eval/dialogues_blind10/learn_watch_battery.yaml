name: Adaeze teaches a new battery for a stopped watch; Trevor gets it, Nisha (snapped strap) does not
description: >
  Written blind (see README.md). Day 1 Adaeze teaches: my watch has stopped -> I will miss
  my train -> get a new battery put in at the kiosk. Day 2 Trevor says the hands of his
  wristwatch have not moved. Day 3 Nisha's watch strap has snapped: a watch problem, but
  not one a battery solves.
sessions:
  - speaker: Adaeze
    turns:
      - say: "Oh, how irritating."
        expect: {act: ask_bothered}
      - say: "Yes, something is."
        expect: {act: ask_problem}
      - say: "My watch has stopped."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I will miss my train."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By getting a new battery put in at the kiosk."
        expect: {act: learned}
  - speaker: Trevor
    day: 2
    turns:
      - say: "The hands on my wristwatch haven't budged since breakfast."
        expect: {act: suggest, matches: "batter"}
  - speaker: Nisha
    day: 3
    turns:
      - say: "The strap on my watch has snapped."
        expect: {not_act: suggest}
