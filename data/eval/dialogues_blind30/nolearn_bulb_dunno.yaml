# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "Someone with dyspraxia gives up at the solution question; nothing is learned"
description: "Setting: lighting shop. Day 1 Sam (someone with dyspraxia who types slowly and drops words) runs the learning dialogue up to the solution question, then answers with a non-answer ('dunno forget it sorry'), which must not be learned. Day 2 Sven (Swedish learner) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Sam"
    day: 1
    turns:
      - say: "so anoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "bulb keep flicker in hall"
        expect: {act: ask_why}
      - say: "give me headache every night"
        expect: {act: ask_solvable}
      - say: "yes think so"
        expect: {act: ask_solution}
      - say: "dunno forget it sorry"
        expect: {not_act: learned}
  - speaker: "Sven"
    day: 2
    turns:
      - say: "The lamp in my hallway is blinking on and off all the time."
        expect: {not_act: suggest, not_matches: "dunno|forget it"}
expect_no_knowledge:
  - {problem: "bulb keeps flickering", solution: "dunno forget it"}
