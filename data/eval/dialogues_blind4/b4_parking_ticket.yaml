name: Keith loses his parking ticket, Sarah can't find hers; someone who found theirs gets nothing
sessions:
  - speaker: Keith
    turns:
      - say: "I've lost my parking ticket."
        expect: {act: ask_why}
      - say: "can't get out the car park without it can I"
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "Go to the customer service desk, they give you a lost ticket"
        expect: {act: learned}
  - speaker: Sarah
    day: 2
    turns:
      - say: "I can't find my car park ticket anywhere!"
        expect: {act: suggest, matches: "customer service"}
  - speaker: Phil
    day: 2
    turns:
      - say: "Ahh, found my ticket, it was in my back pocket all along."
        expect: {not_act: [suggest, ask_why]}
