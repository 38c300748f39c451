# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Mick answers how to stop balloons going flat with a joke; nothing is learned
description: >
  Party balloon shop, Christmas night. A man who swears mildly complains that his balloons are
  going flat, says the party will look rubbish, agrees it can be solved, then jokes that you
  breathe the helium and talk in a squeaky voice. Nothing may be learned; on day 2 a Colombian
  speaker whose balloons are going saggy must not get the joke.
sessions:
  - speaker: Mick
    day: 1
    turns:
      - say: "Bloody hell, what a palaver."
        expect: {act: ask_bothered}
      - say: "Yeah, damn right there is."
        expect: {act: ask_problem}
      - say: "My balloons are going flat already."
        expect: {act: ask_why}
      - say: "The party'll look rubbish."
        expect: {act: ask_solvable}
      - say: "Yeah, course it can."
        expect: {act: ask_solution}
      - say: "Just breathe in all the helium and talk in a squeaky voice, haha."
        expect: {not_act: learned}
  - speaker: Camila
    day: 2
    turns:
      - say: "Ay, my balloons are going all saggy and the party is tonight."
        expect: {not_act: suggest, not_matches: "squeaky|breathe"}
expect_no_knowledge:
  - {problem: "balloons are going flat", solution: "breathe in all the helium"}
