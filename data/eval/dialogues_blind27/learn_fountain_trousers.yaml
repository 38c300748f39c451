# Blind dialogue suite, blind27 (written 2026-12-25 from the background and the suite format only).
name: "blind27: Sigrun learns about fountain-soaked trousers, Morag benefits, Keoni's near splash is left alone"
description: >
  Fountain and water feature, Christmas Day evening. An Icelandic learner teaches that trousers
  splashed by the fountain mean a wet, cold ride home, solved with the hand dryer in the toilets.
  A Highland Scot says the same in dialect; a Hawaiian only nearly got splashed (averted).
sessions:
  - speaker: Sigrun
    day: 1
    turns:
      - say: "Oh, this is not how I wanted to spend Christmas evening."
        expect: {act: ask_bothered}
      - say: "Yes, a little, yes."
        expect: {act: ask_problem}
      - say: "The fountain splashed water all over my trousers."
        expect: {act: ask_why}
      - say: "I will be wet and cold on the bus home."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "Dry them under the hand dryer in the toilets."
        expect: {act: learned}
  - speaker: Morag
    day: 2
    turns:
      - say: "That water feature's gone and soaked my trousers, I'm fair drookit."
        expect: {act: suggest, matches: "dryer"}
      - say: "Oh that's grand, thanks very much."
        expect: {act: welcome}
  - speaker: Keoni
    day: 3
    turns:
      - say: "Brah, the fountain almost got my shorts but I jumped back in time, all good."
        expect: {not_act: suggest, not_matches: "dryer"}
expect_knowledge:
  - {problem: "the fountain splashed my trousers", cause: "be wet and cold", solution: "dry them under the hand dryer"}
