name: A lost child; the second parent panics about a daughter
sessions:
  - speaker: Mark
    turns:
      - say: Oh god, I've lost my son.
        expect: {act: ask_why}
      - say: hes only five, he could get hurt
        expect: {act: ask_solvable}
      - say: "yes please"
        expect: {act: ask_solution}
      - say: Tell the security guards, they can put out an announcement.
        expect: {act: learned}
  - speaker: Emma
    day: 2
    turns:
      - say: I can't find my daughter anywhere!
        expect: {act: suggest, matches: "security"}
      - say: Thank you
        expect: {act: welcome}
