name: "Kelly does not know how to solve the sold-out robot dog; nothing is learned and Sam gets no suggestion"
description: >
  Blind suite (written 24 December 2026). Toy shop, last-minute presents. The answer to "How?"
  is "no idea", so there is no solution to learn or pass on.
sessions:
  - speaker: Kelly
    day: 1
    turns:
      - say: "Honestly, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The toy shop has sold out of the robot dog."
        expect: {act: ask_why}
      - say: "My son will be gutted on Christmas morning."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "honestly no idea, I've tried literally everywhere"
        expect: {not_act: learned}
  - speaker: Sam
    day: 2
    turns:
      - say: "every shop's run out of those robot puppies, my daughter's going to be heartbroken"
        expect: {not_act: suggest}
