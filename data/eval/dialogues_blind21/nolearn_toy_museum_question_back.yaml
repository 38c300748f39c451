# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Ron gives no real solution (question back) for can't read the little signs at the pop-up museum of toys; nothing is learned"
description: "Setting: pop-up museum of toys. Ron (elderly man with his wife who has dementia) runs the learning dialogue up to the question how to solve it, then answers with a question back, which must not be learned. On day 2 Amina (Somali learner of English) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Ron"
    turns:
      - say: "Oh, this is a bit much."
        expect: {act: ask_bothered}
      - say: "Well, yes, there is."
        expect: {act: ask_problem}
      - say: "I can't read the little signs by the toys."
        expect: {act: ask_why}
      - say: "I don't know what I'm looking at."
        expect: {act: ask_solvable}
      - say: "I should think so."
        expect: {act: ask_solution}
      - say: "Why are you asking me? You're the robot."
        expect: {not_act: learned}
  - speaker: "Amina"
    day: 2
    turns:
      - say: "The writing next to the toys is too small, I cannot read."
        expect: {not_act: suggest, not_matches: "you're the robot|why are you asking"}
expect_no_knowledge:
  - {problem: "can't read the little signs", solution: "why are you asking me"}
