name: "Pet-friendly mall: a thirsty dog and the water bowls"
description: >-
  Blind9 learning suite. Frankie teaches problem, cause and solution on day 1 in the order of
  the background's example; Imogen states the same problem in other words on day 2 and must get
  the suggestion; Des has a near miss on day 3 and must not.
sessions:
  - speaker: Frankie
    day: 1
    turns:
      - say: "ugh so annoying"
        expect: {act: ask_bothered}
      - say: "yes"
        expect: {act: ask_problem}
      - say: "My dog is thirsty."
        expect: {act: ask_why}
      - say: "he'll overheat in here"
        expect: {act: ask_solvable}
      - say: "yes"
        expect: {act: ask_solution}
      - say: "By using the free water bowls by the east entrance."
        expect: {act: learned}
  - speaker: Imogen
    day: 2
    turns:
      - say: "poor Alfie's tongue is hanging out, he's not had a drink since we left the house"
        expect: {act: suggest, matches: "bowl"}
      - say: "aw thank you"
        expect: {act: welcome}
  - speaker: Des
    day: 3
    turns:
      - say: "my dog's starving, he's been sniffing every bin we pass"
        expect: {not_act: suggest}
