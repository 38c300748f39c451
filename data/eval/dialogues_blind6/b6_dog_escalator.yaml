name: Wendy's dog is scared of the escalator, Ian gets the lift tip; Kate's barking dog does not
description: Blind set 6. A pet problem about getting between floors; the near miss is another dog behaviour.
sessions:
  - speaker: Wendy
    turns:
      - say: "The dog won't go up the escalator, he's terrified of it"
        expect: {act: ask_why}
      - say: "we can't get upstairs to the pet shop"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "take him in the lift instead, it's round the back of the food court"
        expect: {act: learned}
  - speaker: Ian
    day: 2
    turns:
      - say: "my dog's too scared to get on the escalator"
        expect: {act: suggest, matches: "lift"}
  - speaker: Kate
    day: 2
    turns:
      - say: "my dog keeps barking at everyone who walks past"
        expect: {not_act: suggest, not_matches: "lift"}
