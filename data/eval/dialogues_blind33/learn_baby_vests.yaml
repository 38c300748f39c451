# Blind dialogue suite, blind33 (written 2026-12-25 from the background and the suite format only).
name: "Adaeze teaches that a baby crying at vests over her head wants envelope-neck vests; Ursula benefits"
description: "Baby clothes shop. An Igbo mother teaches; a Swiss German mother's little one screams when tops go over his face; a Bangladeshi Bengali father's daughter has outgrown her vests, a different trouble."
sessions:
  - speaker: "Adaeze"
    day: 1
    turns:
      - say: "Hmm, this evening sef."
        expect: {act: ask_bothered}
      - say: "Yes, something is bothering me."
        expect: {act: ask_problem}
      - say: "My baby cries every time I pull a vest over her head."
        expect: {act: ask_why}
      - say: "She will get scratched and we will both be crying in the shop."
        expect: {act: ask_solvable}
      - say: "Yes, it can."
        expect: {act: ask_solution}
      - say: "Buy vests with envelope necks, so you pull them down over the shoulders."
        expect: {act: learned}
  - speaker: "Ursula"
    day: 2
    turns:
      - say: "Dressing my little one is terrible, he screams always when the top goes over his face."
        expect: {act: suggest, matches: "envelope"}
      - say: "Merci vielmal, thank you."
        expect: {act: welcome}
  - speaker: "Tanvir"
    day: 3
    turns:
      - say: "My daughter's vests are too small now, she has grown so fast."
        expect: {not_act: suggest, not_matches: "envelope"}
expect_knowledge:
  - {problem: "baby cries when a vest goes over her head", cause: "she will get scratched", solution: "buy vests with envelope necks"}
