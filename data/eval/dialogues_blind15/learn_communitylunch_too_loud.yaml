name: "Edith teaches about not hearing anyone at the Christmas lunch, Winston benefits, Dorothy's trouble is already over"
description: "Christmas Day community lunch. Teacher is an older formal speaker; paraphrase in Jamaican patois; near miss is the same trouble already over. Written blind, 2026-12-24."
sessions:
  - speaker: "Edith"
    day: 1
    turns:
      - say: "Oh dear, this is rather trying."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I cannot hear anyone at my table over the music."
        expect: {act: ask_why}
      - say: "I will feel left out of the conversation."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By moving to the quiet table by the window."
        expect: {act: learned}
  - speaker: "Winston"
    day: 2
    turns:
      - say: "Di music so loud mi cyaan hear nobody at di table."
        expect: {act: suggest, matches: "quiet table"}
      - say: "Tank yuh, mi dear."
        expect: {act: welcome}
  - speaker: "Dorothy"
    day: 3
    turns:
      - say: "I couldn't hear a thing earlier, but they've turned the music down now."
        expect: {not_act: suggest, not_matches: "quiet table"}
expect_knowledge:
  - {solution: "move to the quiet table by the window"}
