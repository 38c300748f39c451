# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Dmitri teaches the cooling pad for an overheating laptop, Vinnie benefits
description: >
  Gaming PC shop. Day 1 a Russian learner of English (dropped articles) teaches that an
  overheating laptop switches off mid-game and a cooling pad helps. Day 2 a New Jersey
  commuter says the same in his own words ("runnin' way too hot"). Day 3 a Queensland tradie
  had the same trouble this morning but it is over now: no suggestion.
sessions:
  - speaker: Dmitri
    day: 1
    turns:
      - say: "Ech, so annoying, really."
        expect: {act: ask_bothered}
      - say: "Yes, is bothering me."
        expect: {act: ask_problem}
      - say: "My laptop is overheating."
        expect: {act: ask_why}
      - say: "It will switch off in middle of game."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "Put it on cooling pad."
        expect: {act: learned}
  - speaker: Vinnie
    day: 2
    turns:
      - say: "My laptop's runnin' way too hot, I swear it's gonna melt."
        expect: {act: suggest, matches: "cooling pad"}
      - say: "Thanks, pal, appreciate it."
        expect: {act: welcome}
  - speaker: Shane
    day: 3
    turns:
      - say: "Me laptop was overheatin' this mornin' but she's right now, I blew the dust out the fan."
        expect: {not_act: suggest, not_matches: "cooling pad"}
expect_knowledge:
  - {problem: "laptop is overheating", cause: "switch off in the middle of a game", solution: "put it on a cooling pad"}
