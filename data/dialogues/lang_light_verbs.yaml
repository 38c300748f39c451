name: Linking verbs and "have got" meet the plain form
knowledge:
  - {problem: I am cold, cause: I will get ill, solution: drink a hot tea, taught_by: Zak}
  - {problem: I have a cough, cause: I can't sleep, solution: buy cough sweets at the chemist, taught_by: Zak}
sessions:
  - speaker: Amy
    turns:
      - say: I feel cold.
        expect: {act: suggest, solution: drink a hot tea}
  - speaker: Bea
    turns:
      - say: I'm feeling really cold.
        expect: {act: suggest, solution: drink a hot tea}
  - speaker: Cy
    turns:
      - say: I've got a nasty cough.
        expect: {act: suggest, solution: buy cough sweets at the chemist}
  - speaker: Di
    turns:
      - say: I have a terrible cough.
        expect: {act: suggest, solution: buy cough sweets at the chemist}
