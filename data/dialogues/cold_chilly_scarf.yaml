name: Chilly, not freezing - other words for the cold, in caps and curly quotes
description: >
  A different cold problem, said with contractions, capitals, typographic apostrophes and fillers.
  "chilly" is its own concept (not "freezing"): it is learned separately and suggested to Lars.
knowledge:
  - {problem: freezing, cause: get cold, solution: wear a coat, context: [temperature], taught_by: Max}
sessions:
  - speaker: Jonas
    turns:
      - say: Um, it’s kinda CHILLY in here, isn’t it?
        expect: {act: ask_why, text: "I have no solution for this. I am sorry. I would like to understand, why being chilly is a problem."}
      - say: Well… I might catch a cold.
        expect: {act: ask_solvable}
      - say: YES!
        expect: {act: ask_solution}
      - say: Put on a warm scarf.
        expect: {act: learned, text: "OK, good to know."}
  - speaker: Lars
    day: 2
    turns:
      - say: "it's really chilly today"
        expect:
          act: suggest
          problem: chilly
          cause: catch a cold
          solution: put on a warm scarf
          text: In order to avoid catching a cold, you should put on a warm scarf.
      - say: I’M FREEZING.
        expect: {act: suggest, solution: wear a coat, text: "In order to avoid getting cold, you should wear a coat."}
expect_knowledge:
  - {problem: chilly, cause: catch a cold, solution: put on a warm scarf}
  - {problem: freezing, cause: get cold, solution: wear a coat}
