name: Forgot where the car is parked; the second visitor says it another way
sessions:
  - speaker: Linda
    turns:
      - say: I can't remember where I parked my car.
        expect: {act: ask_why}
      - say: I'll be wandering round the car park for ages.
        expect: {act: ask_solvable}
      - say: "I guess so"
        expect: {act: ask_solution}
      - say: Ask at the information desk, they can look up your number plate on the cameras.
        expect: {act: learned}
  - speaker: Dave
    day: 2
    turns:
      - say: I've no idea where I left the car.
        expect: {act: suggest, matches: "information desk"}
      - say: Thanks.
        expect: {act: welcome}
