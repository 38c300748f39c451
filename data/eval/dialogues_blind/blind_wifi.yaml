name: The wifi does not work; the second visitor cannot get on the wi-fi
sessions:
  - speaker: Ben
    turns:
      - say: The wifi isn't working.
        expect: {act: ask_why}
      - say: I can't show my cinema tickets.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: Ask at the info desk for the new password.
        expect: {act: learned}
  - speaker: Maria
    day: 2
    turns:
      - say: The wi-fi is not working for me.
        expect: {act: suggest, matches: "password"}
      - say: Ok thank you
        expect: {act: welcome}
