name: Mo's son has a nosebleed, Sally gets the pinch tip; Greg's son's runny nose does not
description: Blind set 6. A small health problem of a child; the near miss is another nose problem.
sessions:
  - speaker: Mo
    turns:
      - say: "Oh no, my son's got a nosebleed"
        expect: {act: ask_why}
      - say: "it's dripping all down his school shirt"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "pinch the soft bit of his nose and lean him forward for ten minutes"
        expect: {act: learned}
  - speaker: Sally
    day: 2
    turns:
      - say: "my boy's nose is bleeding"
        expect: {act: suggest, matches: "pinch"}
      - say: "thank you"
        expect: {act: welcome}
  - speaker: Greg
    day: 2
    turns:
      - say: "my son's got a really runny nose"
        expect: {not_act: suggest, not_matches: "pinch"}
