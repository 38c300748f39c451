name: Priya's feet hurt in her heels, Joanne's feet ache and gets insoles; Derek's cold feet get nothing
description: Blind set 5. Learning from a chatty teacher; a plain paraphrase must get the suggestion, cold feet must not.
sessions:
  - speaker: Priya
    turns:
      - say: "my feet are killing me in these heels"
        expect: {act: ask_why}
      - say: "cant walk another step honestly"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "Pop into the shoe shop on level 1 and get some gel insoles"
        expect: {act: learned}
  - speaker: Joanne
    day: 2
    turns:
      - say: "My feet really hurt."
        expect: {act: suggest, matches: "insole"}
      - say: "oh thanks!"
        expect: {act: welcome}
  - speaker: Derek
    day: 2
    turns:
      - say: "Brr my feet are like blocks of ice"
        expect: {not_act: suggest, not_matches: "insole"}
