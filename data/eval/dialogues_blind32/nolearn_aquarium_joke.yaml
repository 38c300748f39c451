# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Sipho's broken tank heater, answered with a joke, is not learned"
description: "Tropical fish and aquarium shop. A Zulu speaker answers How? with a joke; nothing may be learned, and a Khmer speaker with the same trouble gets no suggestion of it."
sessions:
  - speaker: "Sipho"
    day: 1
    turns:
      - say: "Eish, this evening, hey."
        expect: {act: "ask_bothered"}
      - say: "Yebo, yes."
        expect: {act: "ask_problem"}
      - say: "The heater in my fish tank stopped working."
        expect: {act: "ask_why"}
      - say: "The fish will get cold and die."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think so."
        expect: {act: "ask_solution"}
      - say: "Knit them tiny woolly jumpers, haha!"
        expect: {not_act: "learned"}
  - speaker: "Dara"
    day: 2
    turns:
      - say: "Excuse me, my aquarium heater is broken, the water getting cold for my fish."
        expect: {not_act: "suggest", not_matches: "jumper|knit"}
expect_no_knowledge:
  - {problem: "The heater in my fish tank stopped working", solution: "Knit them tiny woolly jumpers, haha"}
  - {solution: "Knit them tiny woolly jumpers, haha"}
  - {solution: "knit them tiny woolly jumpers"}
