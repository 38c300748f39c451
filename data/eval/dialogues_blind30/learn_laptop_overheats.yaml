# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A builder teaches blowing the dust out of an overheating laptop; a Czech learner benefits"
description: "Setting: laptop repair counter. Day 1 Craig (builder) teaches, in the pattern of the background's first conversation: problem 'laptop gets hot', cause 'switch itself off', solution 'blow the dust out of the fan with compressed air'. Day 2 Tomáš (Czech learner) states the same problem in other words and must get the suggestion. Day 3 Janet (customer) has a near miss (the charger overheating (a safety matter), not the laptop) and must not get it."
sessions:
  - speaker: "Craig"
    day: 1
    turns:
      - say: "Typical. Just flippin' typical."
        expect: {act: ask_bothered}
      - say: "Yeah, summat is."
        expect: {act: ask_problem}
      - say: "My laptop gets red hot after ten minutes."
        expect: {act: ask_why}
      - say: "It'll just switch itself off in the middle of my invoices."
        expect: {act: ask_solvable}
      - say: "Yeah, should be."
        expect: {act: ask_solution}
      - say: "Blow the dust out of the fan with a can of compressed air."
        expect: {act: learned}
  - speaker: "Tomáš"
    day: 2
    turns:
      - say: "My notebook is overheating, you can fry egg on it."
        expect: {act: suggest, matches: "compressed air|dust"}
      - say: "Děkuji, thanks a lot."
        expect: {act: welcome}
  - speaker: "Janet"
    day: 3
    turns:
      - say: "My laptop charger's getting hot and smells like burning plastic."
        expect: {not_act: suggest, not_matches: "compressed air|dust"}
expect_knowledge:
  - {problem: "laptop gets hot", cause: "switch itself off", solution: "blow the dust out of the fan with compressed air"}
