# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Jethro teaches a bike chain that has come off, Chanda benefits"
description: "Bike park. A Somerset cider farmer teaches; a Zambian student paraphrases (slipped off the gears); an Orkney fisherman's rusty squeaking chain is a different problem."
sessions:
  # day 1, bike park: the teacher
  - speaker: "Jethro"
    day: 1
    turns:
      - say: "Well, 'tis a proper nuisance, this."
        expect: {act: ask_bothered}
      - say: "Ar, that 'tis."
        expect: {act: ask_problem}
      - say: "Me bike chain's come off."
        expect: {act: ask_why}
      - say: "Oi can't ride 'ome to the farm."
        expect: {act: ask_solvable}
      - say: "Ar, reckon so."
        expect: {act: ask_solution}
      - say: "Turn the bike upside down and hook the chain back on the front cog."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Chanda"
    day: 2
    turns:
      - say: "Excuse me, my bicycle chain has slipped off the gears."
        expect: {act: suggest, matches: "cog"}
      - say: "Thank you very much, you are kind."
        expect: {act: welcome}
  # day 3: a near miss (different problem: rusty, squeaking chain)
  - speaker: "Magnus"
    day: 3
    turns:
      - say: "Me bike chain's aal rusty an' squeakin' something terrible."
        expect: {not_act: suggest, not_matches: "cog"}
expect_knowledge:
  - {problem: "bike chain come off", cause: "can't ride home", solution: "hook the chain back on the front cog"}
