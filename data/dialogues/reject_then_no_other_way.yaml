name: Rejecting every suggestion, and not knowing another way
description: >
  Two solutions for noise are known. Dora rejects both; the robot then asks whether there is
  another way, and when she does not know one it says so kindly. Nothing new is stored.
knowledge:
  - {problem: loud, cause: get a headache, solution: wear earplugs, context: [noise], taught_by: Rosa}
  - {problem: loud, cause: get a headache, solution: go to the quiet room, context: [noise], taught_by: Sam}
sessions:
  - speaker: Dora
    turns:
      - say: "It's sooo noisy here."
        expect: {act: suggest, solution: wear earplugs}
      - say: No thanks, I hate earplugs.
        expect: {act: suggest, solution: go to the quiet room, not_matches: earplugs}
      - say: Nah.
        expect: {act: ask_solvable, text: "Is there another way to avoid getting a headache?"}
      - say: I have no idea.
        expect: {act: sympathize, not_act: learned}
expect_no_knowledge:
  - {solution: hate earplugs}
  - {solution: no idea}
