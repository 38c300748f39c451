name: Raj has no phone signal, Beth gets the wifi tip; Pete's frozen phone screen does not
description: Blind set 6. A phone problem; the near miss is another phone problem.
sessions:
  - speaker: Raj
    turns:
      - say: "there's no signal in here at all and I need to ring my wife"
        expect: {act: ask_why}
      - say: "she'll be waiting outside and won't know where I am"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "connect to the free mall wifi and call her on whatsapp"
        expect: {act: learned}
  - speaker: Beth
    day: 2
    turns:
      - say: "I can't get any reception on my phone in this place"
        expect: {act: suggest, matches: "wi-?fi"}
      - say: "ah thanks"
        expect: {act: welcome}
  - speaker: Pete
    day: 2
    turns:
      - say: "my phone screen's frozen and it won't do anything"
        expect: {not_act: suggest, not_matches: "wi-?fi"}
