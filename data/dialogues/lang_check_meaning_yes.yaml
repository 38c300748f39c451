name: "\"Do you mean like being cold?\" - yes, and the next person meets being cold without being asked"
description: >
  "parky" is close to cold (WordNet puts it beside chilly) but not the same word. The robot knows
  about being cold, so it checks, offering the solution on that condition; Ada's yes is stored, Ada gets the solution, and Ben, the next
  day, is not asked again. Being bored is close to nothing known: no check, the usual why.
knowledge:
  - {problem: I am cold, cause: I will get ill, solution: drink a hot tea, taught_by: Eli}
sessions:
  - speaker: Ada
    turns:
      - say: I'm so parky.
        expect: {act: [check_meaning, suggest], text: "Do you mean like being cold? If so, in order to avoid getting ill, you should drink a hot tea."}
      - say: "Yes."
        expect: {act: suggest, solution: drink a hot tea, text: "In order to avoid getting ill, you should drink a hot tea."}
      - say: Thanks!
        expect: {act: welcome}
  - speaker: Ben
    day: 2
    turns:
      - say: I am parky.
        expect: {act: suggest, not_act: check_meaning, solution: drink a hot tea}
      - say: Thank you.
        expect: {act: welcome}
      - say: I am so bored.
        expect: {act: ask_why, not_act: check_meaning, matches: "why being bored is a problem"}
