name: Nothing to suggest - a knowledgeable robot hears non-problems that share words with what it knows
knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat}
  - {problem: hungry, cause: get grumpy, solution: eat something}
  - {problem: lost my keys, cause: cannot get home, solution: ask at the information desk}
  - {problem: phone is dead, cause: cannot call anyone, solution: charge it at the charging station}
sessions:
  - speaker: Jo
    turns:
      - say: I love the frozen yoghurt stall here.
        expect: {not_act: suggest, not_matches: "coat"}
      - say: This cake is wicked.
        expect: {not_act: suggest, not_matches: "eat something"}
      - say: "No worries, I've found my keys, they were in my pocket."
        expect: {not_act: suggest, not_matches: "information desk"}
      - say: "My phone's fully charged, thanks."
        expect: {not_act: suggest, not_matches: "charg"}
      - say: "That burger was to die for, I'm stuffed."
        expect: {not_act: suggest}
      - say: Lovely weather today, isn't it?
        expect: {not_act: suggest}
      - say: Thanks, bye!
        expect: {act: goodbye, not_act: suggest}
