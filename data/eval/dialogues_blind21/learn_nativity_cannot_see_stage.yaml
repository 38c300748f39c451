# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Chloe teaches about can't see the stage at the nativity play on the atrium stage, Dean benefits"
description: "Setting: nativity play on the atrium stage. Teacher Chloe (pregnant woman) on day 1; Dean (Essex) states the same problem in other words on day 2; Bob (elderly man with his wife) on day 3 is a near miss: hear instead of see."
sessions:
  - speaker: "Chloe"
    turns:
      - say: "Oh, honestly, this is rubbish."
        expect: {act: ask_bothered}
      - say: "Yes, actually."
        expect: {act: ask_problem}
      - say: "I can't see the stage."
        expect: {act: ask_why}
      - say: "I'll miss my son being a shepherd."
        expect: {act: ask_solvable}
      - say: "I think so, yes."
        expect: {act: ask_solution}
      - say: "Go up to the balcony on the first floor, you can look right down on the stage."
        expect: {act: learned}
  - speaker: "Dean"
    day: 2
    turns:
      - say: "Can't see nothing of the nativity from back here, mate."
        expect: {act: suggest, matches: "balcony"}
      - say: "Cheers, you're a diamond."
        expect: {act: welcome}
  - speaker: "Bob"
    day: 3
    turns:
      - say: "I can't hear the stage, the microphone's far too quiet."
        expect: {not_act: suggest, not_matches: "balcony"}
expect_knowledge:
  - {problem: "can't see the stage", cause: "miss my son being a shepherd", solution: "go up to the balcony"}
