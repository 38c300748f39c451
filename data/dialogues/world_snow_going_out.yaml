name: The world key - snow on the ground, a visitor going out
description: >
  Knowledge taught before the sessions says that snow makes you slip and boots help, in the weather
  context. The suite's top-level `world` says it is snowing: a visitor who is leaving gets the
  boots suggestion unasked. A later session changes the world to sun, and nothing is suggested.
knowledge:
  - {problem: snow, cause: slipping, solution: wear boots, context: [weather], taught_by: Ylva}
world: {weather: snow}
sessions:
  - speaker: Xaver
    turns:
      - say: Right, I'm leaving now.
        expect: {act: [suggest, goodbye], cause: slip, solution: wear boots, text: "In order to avoid slipping, you should wear boots. Goodbye! Take care."}
      - say: Cheers!
        expect: {act: welcome}
  - speaker: Zoe
    day: 2
    world: {weather: sun}
    turns:
      - say: I'm heading out.
        expect: {act: chat, not_act: suggest, not_matches: boots}
