name: Linda's mum can't walk far, Raj's mother who struggles with distance gets a wheelchair; Sue's mum with poor eyesight does not
description: Blind set 5. An elderly parent; the near miss is another trouble of a mother.
sessions:
  - speaker: Linda
    turns:
      - say: "My mum can't walk very far anymore and this place is huge"
        expect: {act: ask_why}
      - say: "she gets worn out and has to sit down every few shops"
        expect: {act: ask_solvable}
      - say: "yes love"
        expect: {act: ask_solution}
      - say: "Borrow one of the free wheelchairs from customer services"
        expect: {act: learned}
  - speaker: Raj
    day: 2
    turns:
      - say: "My mother struggles to walk long distances"
        expect: {act: suggest, matches: "wheelchair"}
      - say: "cheers, that's really helpful"
        expect: {act: welcome}
  - speaker: Sue
    day: 2
    turns:
      - say: "Me mum can't read the signs, her eyesight's going"
        expect: {not_act: suggest, not_matches: "wheelchair"}
