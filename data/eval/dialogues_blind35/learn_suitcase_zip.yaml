# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: a luggage shop, Christmas Day evening, the mall open late.
# Teacher: Liam (Mancunian). Day 2: Bikash (Nepali learner). Day 3: Annelie (South African).
name: "blind35 luggage shop: Liam teaches what to do about a broken suitcase zip, Bikash benefits"
description: "Learning suite. Day 3 is a different problem that sounds alike (a suitcase that is too heavy)."
sessions:
  - speaker: "Liam"
    day: 1
    turns:
      - say: "Honestly, our kid, you couldn't make it up."
        expect: {act: "ask_bothered"}
      - say: "Yeah, proper is, mate."
        expect: {act: "ask_problem"}
      - say: "The zip on me suitcase has gone."
        expect: {act: "ask_why"}
      - say: "All me clothes'll fall out at the airport tomorrow."
        expect: {act: "ask_solvable"}
      - say: "Yeah, should be."
        expect: {act: "ask_solution"}
      - say: "Wrap one of them luggage straps round it."
        expect: {act: "learned"}
  - speaker: "Bikash"
    day: 2
    turns:
      - say: "Brother, the zipper of my bag is broken, it will not close"
        expect: {act: "suggest", matches: "strap"}
      - say: "Dhanyabad, thank you brother."
        expect: {act: "welcome"}
  - speaker: "Annelie"
    day: 3
    turns:
      - say: "Ag, my suitcase is way too heavy, they'll make me pay extra at the airport"
        expect: {not_act: "suggest", not_matches: "strap"}
expect_knowledge:
  - {problem: "zip on my suitcase has gone", cause: "clothes fall out at the airport", solution: "wrap a luggage strap round it"}
