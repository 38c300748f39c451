name: Typos and contractions without apostrophes
knowledge:
  - {problem: It is freezing, cause: get cold, solution: wear a coat, taught_by: Max}
  - {problem: I lost my keys, cause: I can't get home, solution: ask at the information desk, taught_by: Max}
  - {problem: I forgot my umbrella, cause: I will get wet, solution: buy one at the rain gear shop, taught_by: Max}
sessions:
  - speaker: Lou
    turns:
      - say: im freezng
        expect: {act: suggest, solution: wear a coat}
  - speaker: Mo
    turns:
      - say: ive lost my keys
        expect: {act: suggest, solution: ask at the information desk}
  - speaker: Ned
    turns:
      - say: i forgot my umbrela
        expect: {act: suggest, solution: buy one at the rain gear shop}
