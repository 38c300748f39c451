# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Morwenna at the gift-wrapping station teaches about ripping corners; Arjun benefits; being torn between papers is left alone"
description: >
  Morwenna (Cornish) teaches that wrapping paper ripping at the corners makes the presents look a
  mess, and that folding the corners in instead of pulling them tight solves it. Next day Arjun
  (Indian English) says the gift paper tears at every corner and must be told to fold them. On day 3
  Sophie is "torn" between two papers: a figurative use, not a problem.
sessions:
  - speaker: Morwenna
    day: 1
    turns:
      - say: "Bleddy nuisance, this is."
        expect: {act: ask_bothered}
      - say: "'Tis, yes."
        expect: {act: ask_problem}
      - say: "The wrapping paper keeps ripping at the corners."
        expect: {act: ask_why}
      - say: "The presents will look a proper mess."
        expect: {act: ask_solvable}
      - say: "Yes, my lover."
        expect: {act: ask_solution}
      - say: "By folding the corners in instead of pulling them tight."
        expect: {act: learned}
  - speaker: Arjun
    day: 2
    turns:
      - say: "The gift paper is tearing at every corner when I am wrapping."
        expect: {act: suggest, matches: "fold"}
      - say: "Thank you, very helpful."
        expect: {act: welcome}
  - speaker: Sophie
    day: 3
    turns:
      - say: "I'm torn between the red paper and the gold one."
        expect: {not_act: suggest, not_matches: "fold"}
expect_knowledge:
  - {problem: "wrapping paper keeps ripping at the corners", cause: "presents will look a proper mess", solution: "fold the corners in instead of pulling them tight"}
