name: Gary loses his parking ticket; Ana cannot find her car park ticket
sessions:
  - speaker: Gary
    turns:
      - say: Hello.
        expect: {act: chat, not_act: [ask_why, suggest]}
      - say: I've lost my parking ticket.
        expect: {act: ask_why}
      - say: Well I can't get out of the car park without it, can I.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: um, you go to the information desk and they print you a new one
        expect: {act: learned}
  - speaker: Ana
    day: 2
    turns:
      - say: I can't find my car park ticket anywhere.
        expect: {act: suggest, matches: "information desk"}
      - say: Thank you so much.
        expect: {act: welcome}
