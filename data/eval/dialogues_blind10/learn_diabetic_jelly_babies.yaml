name: Colin (diabetic) teaches jelly babies for feeling shaky; Precious gets it, Ollie (shaky earlier, fine now) does not
description: >
  Written blind (see README.md). Day 1 Colin teaches: I'm all shaky and sweaty -> I might
  faint -> eat a few jelly babies straight away. Day 2 Precious has gone trembly and clammy
  and thinks her sugar is dropping. Day 3 Ollie was shaking after a run but is fine now.
sessions:
  - speaker: Colin
    turns:
      - say: "Oh, this is no good at all."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "I'm all shaky and sweaty."
        expect: {act: ask_why, matches: "why .*problem"}
      - say: "I might faint."
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: "By eating a few jelly babies straight away."
        expect: {act: learned}
  - speaker: Precious
    day: 2
    turns:
      - say: "I've gone all trembly and clammy, I think my blood sugar's dropping."
        expect: {act: suggest, matches: "jelly bab"}
  - speaker: Ollie
    day: 3
    turns:
      - say: "I was shaking after my run earlier but I've had a sit down and I'm fine now."
        expect: {not_act: suggest}
