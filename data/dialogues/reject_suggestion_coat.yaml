name: Rejecting a suggestion ("No, I don't have a coat")
description: >
  Tina rejects the coat: the robot does not offer it again, asks for another way, and learns it.
  The next person is offered the coat first (it has more support), and after rejecting it, the tea.
knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat, context: [temperature], taught_by: Max}
sessions:
  - speaker: Tina
    turns:
      - say: I'm freezing!
        expect: {act: suggest, solution: wear a coat}
      - say: No, I don't have a coat.
        expect: {act: ask_solvable, text: "Is there another way to avoid getting cold?", not_matches: coat}
      - say: Yeah, I guess.
        expect: {act: ask_solution}
      - say: Drinking a hot tea helps.
        expect: {act: learned}
  - speaker: Ben
    day: 2
    turns:
      - say: it is freezing today
        expect: {act: suggest, solution: wear a coat}
      - say: I don't have one.
        expect: {act: suggest, solution: drink a hot tea, not_matches: coat}
      - say: Good idea.
        expect: {act: chat}
expect_knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat}
  - {problem: freezing, cause: get cold, solution: drink a hot tea}
