name: Nicola trod in chewing gum, Harry gets the ice-cube tip; Ann's hole in her sole does not
description: Blind set 6. A shoe problem; the near miss is a different trouble with the sole of a shoe.
sessions:
  - speaker: Nicola
    turns:
      - say: "yuck, I've trodden in chewing gum and it's all over my shoe"
        expect: {act: ask_why}
      - say: "my shoe keeps sticking to the floor"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "rub an ice cube on it till it goes hard, then scrape it off"
        expect: {act: learned}
  - speaker: Harry
    day: 2
    turns:
      - say: "there's gum stuck to the bottom of my trainer"
        expect: {act: suggest, matches: "ice cube"}
  - speaker: Ann
    day: 2
    turns:
      - say: "there's a hole in the sole of my trainer"
        expect: {not_act: suggest, not_matches: "ice cube"}
