name: Doreen's grandad's hearing aid battery ran out, Aisha gets the opticians tip; Colin's grandad's lost glasses do not
description: Blind set 6. An elderly relative, said by a companion; the near miss is another problem of the same grandad.
sessions:
  - speaker: Doreen
    turns:
      - say: "my grandad's hearing aid battery has run out"
        expect: {act: ask_why}
      - say: "he can't hear what anyone's saying to him, bless him"
        expect: {act: ask_solvable}
      - say: "Yes dear"
        expect: {act: ask_solution}
      - say: "get new batteries from the opticians on the ground floor, they keep them behind the counter"
        expect: {act: learned}
  - speaker: Aisha
    day: 2
    turns:
      - say: "My granddad's hearing aid has stopped working, I think the battery's dead"
        expect: {act: suggest, matches: "batter"}
      - say: "Thanks."
        expect: {act: welcome}
  - speaker: Colin
    day: 2
    turns:
      - say: "my grandad's gone and lost his glasses"
        expect: {not_act: suggest, not_matches: "batter"}
