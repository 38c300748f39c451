name: Synonyms from WordNet meet (furious is angry, chilly is cold, famished is hungry)
knowledge:
  - {problem: I am angry, cause: I will shout at someone, solution: take a deep breath, taught_by: Eli}
  - {problem: I am cold, cause: I will get ill, solution: drink a hot tea, taught_by: Eli}
  - {problem: I am hungry, cause: I will faint, solution: eat a sandwich, taught_by: Eli}
sessions:
  - speaker: Fay
    turns:
      - say: I'm furious.
        expect: {act: suggest, solution: take a deep breath}
  - speaker: Gus
    turns:
      - say: I'm a bit chilly.
        expect: {act: suggest, solution: drink a hot tea}
  - speaker: Hal
    turns:
      - say: I'm famished.
        expect: {act: suggest, solution: eat a sandwich}
  - speaker: Ivy
    turns:
      - say: I'm so cross.
        expect: {act: suggest, solution: take a deep breath}
