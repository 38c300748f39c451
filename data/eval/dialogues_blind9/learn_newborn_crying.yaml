name: "Dad with a newborn: a baby who will not stop crying and the quiet baby room"
description: >-
  Blind9 learning suite. Sam teaches problem, cause and solution on day 1 in the order of
  the background's example; Kwame states the same problem in other words on day 2 and must get
  the suggestion; Olivia has a near miss on day 3 and must not.
sessions:
  - speaker: Sam
    day: 1
    turns:
      - say: "argh this is so annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "The baby won't stop crying."
        expect: {act: ask_why}
      - say: "everyone is staring at me"
        expect: {act: ask_solvable}
      - say: "yeah"
        expect: {act: ask_solution}
      - say: "By taking her to the quiet baby room next to the toilets."
        expect: {act: learned}
  - speaker: Kwame
    day: 2
    turns:
      - say: "my little one's been screaming non stop since we got here and I can't settle him"
        expect: {act: suggest, matches: "baby room"}
      - say: "thanks mate"
        expect: {act: welcome}
  - speaker: Olivia
    day: 3
    turns:
      - say: "the baby's finally asleep, she cried the whole bus ride here"
        expect: {not_act: suggest}
