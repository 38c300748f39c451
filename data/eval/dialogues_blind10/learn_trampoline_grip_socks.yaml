name: Leanne teaches buying grip socks at reception; Shane (Australian) gets it, Kirsty (socks packed) does not
description: >
  Written blind (see README.md). Day 1 Leanne teaches: my daughter has forgotten her grip
  socks -> she won't be allowed on the trampolines -> buy a pair at the reception desk.
  Day 2 Shane, an Australian dad, says his boy left his "jumping socks" at home. Day 3
  Kirsty forgot them last time but has them today: trouble averted.
sessions:
  - speaker: Leanne
    turns:
      - say: "This is so frustrating."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "My daughter has forgotten her grip socks."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "She won't be allowed on the trampolines."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By buying a pair at the reception desk."
        expect: {act: learned}
  - speaker: Shane
    day: 2
    turns:
      - say: "Mate, my boy's left his jumping socks at home, the ones with the grippy bits on the bottom."
        expect: {act: suggest, matches: "reception"}
      - say: "Legend, thanks."
        expect: {act: welcome}
  - speaker: Kirsty
    day: 3
    turns:
      - say: "We forgot the grip socks last time, but I've packed them today."
        expect: {not_act: suggest}
