# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Eleni (Greek) teaches a soft liner for an itchy wig; Jade (stroppy teenager) benefits"
description: >-
  Wig boutique. Day 2: "making my scalp prickle like mad". Day 3 is itchiness of something else (a wool cardigan), where a wig liner makes no sense.
sessions:
  - speaker: "Eleni"
    day: 1
    turns:
      - say: "Ach, Panagia mou, what a day."
        expect: {act: "ask_bothered"}
      - say: "Yes, yes, a little bit."
        expect: {act: "ask_problem"}
      - say: "My wig is very itchy."
        expect: {act: "ask_why"}
      - say: "I scratch my head all the time, people are looking."
        expect: {act: "ask_solvable"}
      - say: "Of course, yes."
        expect: {act: "ask_solution"}
      - say: "By wearing a soft liner under the wig."
        expect: {act: "learned"}
  - speaker: "Jade"
    day: 2
    turns:
      - say: "this wig is making my scalp prickle like mad its unbearable"
        expect: {act: "suggest", matches: "liner"}
      - say: "ok thanks i guess"
        expect: {act: "welcome"}
  - speaker: "Dorothy"
    day: 3
    turns:
      - say: "I'm so sorry to bother you, but this new wool cardigan is terribly itchy."
        expect: {not_act: "suggest", not_matches: "liner"}
expect_knowledge:
  - {problem: "wig is itchy", cause: "scratch my head", solution: "wear a soft liner under the wig"}
