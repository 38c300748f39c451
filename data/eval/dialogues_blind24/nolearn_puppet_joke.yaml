# Blind dialogue suite, blind24 (written 2026-12-24 from the background and the suite format only).
name: "Priya (pregnant, with her partner) answers \"How?\" with a joke; nothing is learned, Lupita gets no suggestion"
description: >-
  Puppet show for toddlers. A toddler scared of the crocodile puppet; the answer to "How?" is a joke (swap her for a braver toddler).
sessions:
  - speaker: "Priya"
    day: 1
    turns:
      - say: "Oh, this is not going how I planned at all."
        expect: {act: "ask_bothered"}
      - say: "Yeah, a bit."
        expect: {act: "ask_problem"}
      - say: "My toddler is scared of the crocodile puppet."
        expect: {act: "ask_why"}
      - say: "She won't stop crying."
        expect: {act: "ask_solvable"}
      - say: "Maybe, yeah."
        expect: {act: "ask_solution"}
      - say: "Swap her for a braver toddler, ha ha, only joking."
        expect: {not_act: "learned"}
  - speaker: "Lupita"
    day: 2
    turns:
      - say: "My little girl is very scared of the crocodile puppet, pobrecita."
        expect: {not_act: "suggest", not_matches: "braver|swap"}
expect_no_knowledge:
  - {problem: "toddler is scared of the crocodile puppet", solution: "swap her for a braver toddler"}
