name: Questions about what the robot knows
description: >
  Before learning, questions get an honest "I do not know"; after Max and Anna taught it, "What can I
  do when it is freezing?" and "What do you know about rain?" are answered from the knowledge.
sessions:
  - speaker: Eve
    turns:
      - say: What do you know?
        expect: {act: tell, text: "I have not learned anything yet."}
      - say: What do you know about rain?
        expect: {act: tell, matches: "do not know anything about rain"}
  - speaker: Max
    turns:
      - say: It is freezing.
        expect: {act: ask_why}
      - say: I will get cold.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: By wearing a coat.
        expect: {act: learned}
  - speaker: Anna
    turns:
      - say: It's raining and I hate it.
        expect: {act: ask_why}
      - say: I'll get wet.
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: Take an umbrella.
        expect: {act: learned}
  - speaker: Eve
    day: 2
    turns:
      - say: What can I do when it is freezing?
        expect: {act: tell, solution: wear a coat, matches: "wear a coat"}
      - say: what do you know about rain?
        expect: {act: tell, matches: "umbrella.*Anna told me", solution: take an umbrella}
      - say: Any tips for when it's raining?
        expect: {act: tell, solution: take an umbrella}
      - say: How can I avoid getting cold?
        expect: {act: tell, solution: wear a coat}
      - say: What do you know?
        expect: {act: tell, matches: "I know 2 things"}
      - say: Tell me about noise.
        expect: {act: tell, matches: "do not know anything about noise"}
