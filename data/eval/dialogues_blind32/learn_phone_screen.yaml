# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Stan teaches about a cracked phone screen, Sokha benefits"
description: "Mobile phone repair stall. A Pittsburgh steelworker teaches; a Khmer learner describes the glass like a spider web; a ten-year-old on mum's phone has a frozen, unresponsive screen (a different trouble)."
sessions:
  - speaker: "Stan"
    day: 1
    turns:
      - say: "Aw jeez, yinz wouldn't believe the night I'm havin'."
        expect: {act: "ask_bothered"}
      - say: "Yeah, there is, n'at."
        expect: {act: "ask_problem"}
      - say: "My phone screen is cracked."
        expect: {act: "ask_why"}
      - say: "I'm gonna cut my thumb on the glass."
        expect: {act: "ask_solvable"}
      - say: "Yeah, sure."
        expect: {act: "ask_solution"}
      - say: "Stick a screen protector over it till the repair guy can fix it."
        expect: {act: "learned"}
  - speaker: "Sokha"
    day: 2
    turns:
      - say: "Sorry, the glass of my mobile is break, many line like spider web."
        expect: {act: "suggest", matches: "protector"}
      - say: "Okun, thank you."
        expect: {act: "welcome"}
  - speaker: "Ellie"
    day: 3
    turns:
      - say: "my mums phone screen wont work when u touch it, its frozen on my game"
        expect: {not_act: "suggest", not_matches: "protector"}
expect_knowledge:
  - {problem: "phone screen cracked", cause: "cut my thumb on the glass", solution: "stick a screen protector over it"}
