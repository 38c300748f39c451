# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Derek at the cloakroom teaches about a lost ticket; Helen benefits; a friend's lost ticket years ago is left alone"
description: >
  Derek teaches that without his cloakroom ticket they won't give him his coat back, and that
  describing what's in the coat pockets to the attendant solves it. Next day Helen, who has a guide
  dog, can't find the little ticket for her coat and must be told about the pockets. On day 3 Nadia
  tells of a friend who lost a cloakroom ticket at a wedding years ago: absent and long ago.
sessions:
  - speaker: Derek
    day: 1
    turns:
      - say: "Typical. Just typical."
        expect: {act: ask_bothered}
      - say: "Yes, it is."
        expect: {act: ask_problem}
      - say: "I've lost my cloakroom ticket."
        expect: {act: ask_why}
      - say: "They won't give me my coat back."
        expect: {act: ask_solvable}
      - say: "Yes, luckily."
        expect: {act: ask_solution}
      - say: "Describe what's in the coat pockets to the attendant."
        expect: {act: learned}
  - speaker: Helen
    day: 2
    turns:
      - say: "I can't find the little ticket they gave me for my coat anywhere."
        expect: {act: suggest, matches: "pocket"}
      - say: "Oh, brilliant, thank you."
        expect: {act: welcome}
  - speaker: Nadia
    day: 3
    turns:
      - say: "My friend lost her cloakroom ticket at a wedding years ago, she still goes on about it."
        expect: {not_act: suggest, not_matches: "pocket"}
expect_knowledge:
  - {problem: "lost my cloakroom ticket", cause: "won't give me my coat back", solution: "describe what's in the coat pockets to the attendant"}
