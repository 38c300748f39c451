# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Nuria teaches that a sliding yoga mat wants a damp towel under it; Declan benefits"
description: "Yoga studio. A Catalan learner teaches problem -> consequence -> solution; a Dublin taxi driver says the same trouble in his own words; a Mongolian speaker's torn mat is a different trouble."
sessions:
  - speaker: "Nuria"
    day: 1
    turns:
      - say: "Uf, this is not my evening, no?"
        expect: {act: ask_bothered}
      - say: "Yes, a little something, yes."
        expect: {act: ask_problem}
      - say: "My yoga mat slides on the floor all the time."
        expect: {act: ask_why}
      - say: "I will slip in the downward dog and hurt my wrists."
        expect: {act: ask_solvable}
      - say: "Yes, I think is possible."
        expect: {act: ask_solution}
      - say: "By putting a damp towel under the mat."
        expect: {act: learned}
  - speaker: "Declan"
    day: 2
    turns:
      - say: "Jaysus, me mat keeps skiddin off across the floorboards every time I stretch."
        expect: {act: suggest, matches: "towel"}
      - say: "Ah sound, thanks a million."
        expect: {act: welcome}
  - speaker: "Batbayar"
    day: 3
    turns:
      - say: "My yoga mat is torn at the corner, my dog chew it."
        expect: {not_act: suggest, not_matches: "towel"}
expect_knowledge:
  - {problem: "yoga mat slides on the floor", cause: "slip and hurt my wrists", solution: "put a damp towel under the mat"}
