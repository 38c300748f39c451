name: Lost car park ticket; the second visitor has "misplaced" it
sessions:
  - speaker: Colin
    turns:
      - say: I've lost my parking ticket.
        expect: {act: ask_why}
      - say: I won't be able to get out of the car park.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: Pay the lost ticket fee at the pay station.
        expect: {act: learned}
  - speaker: Irene
    day: 5
    turns:
      - say: I've misplaced my car park ticket.
        expect: {act: suggest, matches: "lost ticket|pay station"}
      - say: Thank you, dear.
        expect: {act: welcome}
