# Blind dialogue suite, blind26 (written 2026-12-25 from the background and the suite format only).
name: "Josh on a first date teaches the rubber mats on the slippery floor; Kai gets it; a slip already over does not"
description: >
  Ice sculpture display. A nervous teenager on a first date teaches that the floor by the ice
  sculptures is slippery, that he'll fall over in front of his date, and that one walks on the
  rubber mats along the side. On day 2 a Californian surfer says the floor is slick as heck. On
  day 3 an Albanian slipped earlier but it is fine now, sand has been put down: trouble over.
sessions:
  - speaker: Josh
    day: 1
    turns:
      - say: "ugh, this is so, like, annoying"
        expect: {act: ask_bothered}
      - say: "um, yeah, kind of"
        expect: {act: ask_problem}
      - say: "the floor by the ice sculptures is really slippery"
        expect: {act: ask_why}
      - say: "I'll fall over in front of my date"
        expect: {act: ask_solvable}
      - say: "yeah I mean probably?"
        expect: {act: ask_solution}
      - say: "walk on the rubber mats along the side"
        expect: {act: learned}
  - speaker: Kai
    day: 2
    turns:
      - say: "Whoa, dude, the floor by the ice statues is slick as heck."
        expect: {act: suggest, matches: "rubber mat"}
      - say: "Righteous, thanks bro."
        expect: {act: welcome}
  - speaker: Drita
    day: 3
    turns:
      - say: "I slipped by the ice swan this morning, but it is okay now, they put sand down."
        expect: {not_act: suggest, not_matches: "rubber mat"}
expect_knowledge:
  - {problem: "floor is slippery", cause: "fall over", solution: "walk on the rubber mats"}
