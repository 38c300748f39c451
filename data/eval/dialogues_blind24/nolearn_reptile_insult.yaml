# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Joost (Dutch) answers \"How?\" with an insult; nothing is learned, Alfie gets no suggestion"
description: >-
  Reptile handling show. A lizard scratched the teacher's arm; the answer to "How?" is an insult, which must not be learned or repeated.
sessions:
  - speaker: "Joost"
    day: 1
    turns:
      - say: "Pff, this is not so nice."
        expect: {act: "ask_bothered"}
      - say: "Yes, actually, it is."
        expect: {act: "ask_problem"}
      - say: "The lizard scratched my arm."
        expect: {act: "ask_why"}
      - say: "It is bleeding a little and it stings."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think so."
        expect: {act: "ask_solution"}
      - say: "Mind your own business, you nosy tin can."
        expect: {not_act: "learned"}
  - speaker: "Alfie"
    day: 2
    turns:
      - say: "a lizard just scratched my arm at the reptile show"
        expect: {not_act: "suggest", not_matches: "tin can|nosy|own business"}
expect_no_knowledge:
  - {problem: "lizard scratched my arm", solution: "mind your own business"}
