name: "Rain-soaked jacket: taught in plain words, asked for in Glaswegian"
description: >-
  Blind9 learning suite. Ruth teaches problem, cause and solution on day 1 in the order of
  the background's example; Fraser states the same problem in other words on day 2 and must get
  the suggestion; Morag has a near miss on day 3 and must not.
sessions:
  - speaker: Ruth
    day: 1
    turns:
      - say: "this is so annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "My jacket is soaking wet."
        expect: {act: ask_why}
      - say: "I'll be freezing on the bus home"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By drying it under the hand dryers in the toilets."
        expect: {act: learned}
  - speaker: Fraser
    day: 2
    turns:
      - say: "am drookit, that rain came right through ma jacket so it did"
        expect: {act: suggest, matches: "dryer"}
      - say: "cheers pal, thanks"
        expect: {act: welcome}
  - speaker: Morag
    day: 3
    turns:
      - say: "ma jaicket wis soakin earlier but it's dried aff now"
        expect: {not_act: suggest}
