name: A loud mall - ambient noise matters to everybody present
description: >
  Noise is an ambient context: when the robot perceives that the mall is loud, a visitor who is
  just chatting gets the earplug suggestion once (not again in the same conversation). On a quiet
  day (the world key changes) nobody hears about earplugs.
knowledge:
  - {problem: loud, cause: get a headache, solution: wear earplugs, context: [noise], taught_by: Rosa}
world: {noise: loud}
sessions:
  - speaker: Henrik
    turns:
      - say: Hello!
        expect: {act: chat}
      - say: I'm looking for a pair of shoes.
        expect: {act: suggest, solution: wear earplugs, text: "In order to avoid getting a headache, you should wear earplugs."}
      - say: I'm here to buy a present for my wife.
        expect: {act: chat, not_act: suggest}
      - say: It's SO loud in here!
        expect: {act: suggest, solution: wear earplugs}
      - say: Thanks!!
        expect: {act: welcome}
  - speaker: Ida
    day: 2
    world: {noise: quiet}
    turns:
      - say: I'm looking for a pair of shoes.
        expect: {act: chat, not_act: suggest, not_matches: earplugs}
