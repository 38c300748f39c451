name: Darren missed the last bus, Amy gets the taxi tip; Phil, whose missed bus was last night and is sorted, does not
description: Blind set 6. Public transport; the near miss is the same trouble, already over.
sessions:
  - speaker: Darren
    turns:
      - say: "I've missed the last bus home"
        expect: {act: ask_why}
      - say: "I'll be stuck here all night"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "get a taxi from the rank by the north entrance"
        expect: {act: learned}
  - speaker: Amy
    day: 2
    turns:
      - say: "the last bus has gone and I've got no way of getting home"
        expect: {act: suggest, matches: "taxi"}
      - say: "Thank you so much."
        expect: {act: welcome}
  - speaker: Phil
    day: 2
    turns:
      - say: "I missed the last bus last night but my brother came and picked me up"
        expect: {not_act: suggest, not_matches: "taxi"}
