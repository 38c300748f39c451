# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Rhys answers How? with a joke about damp books; nothing is learned and Jordi hears no joke"
description: "Charity book sale. A Cardiff student's second-hand books smell of damp; the answer to How? is a joke (buy a nose that doesn't work). A Catalan speaker with musty paperbacks next day must not be given it."
sessions:
  - speaker: "Rhys"
    day: 1
    turns:
      - say: "Ugh, mun, tonight's been a bit of a mare."
        expect: {act: ask_bothered}
      - say: "Yeah, there is, like."
        expect: {act: ask_problem}
      - say: "The second-hand books I bought smell of damp."
        expect: {act: ask_why}
      - say: "My whole room will end up reeking of mould."
        expect: {act: ask_solvable}
      - say: "Yeah, probably."
        expect: {act: ask_solution}
      - say: "Just buy a nose that doesn't work, haha."
        expect: {not_act: learned}
  - speaker: "Jordi"
    day: 2
    turns:
      - say: "These old paperbacks have a musty smell, like a wet cellar, and it is going in my bag."
        expect: {not_act: suggest, not_matches: "nose"}
expect_no_knowledge:
  - {problem: "second-hand books smell of damp", solution: "buy a nose that doesn't work"}
  - {solution: "buy a nose that doesn't work"}
  - {solution: "Just buy a nose that doesn't work, haha."}
