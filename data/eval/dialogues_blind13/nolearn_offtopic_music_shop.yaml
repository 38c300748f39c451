name: "Music shop: Dazza, a Geordie, names a problem, then jokes and wanders off topic; nothing is learned"
description: >
  Written blind (see README.md). After naming the problem he talks about
  football, tells a joke and leaves. No cause and no solution are ever given,
  so nothing may be learned.
sessions:
  - speaker: Dazza
    day: 1
    turns:
      - say: "Eee, this is doin' me heed in."
        expect: {act: ask_bothered}
      - say: "Yes."
        expect: {act: ask_problem}
      - say: "The drums in the music shop are way too loud."
        expect: {act: ask_why}
      - say: "Anyway, did you see the match? Newcastle were robbed, man."
        expect: {not_act: learned}
      - say: "Here, what do you call a guitarist who's lost his girlfriend? Homeless! Ha!"
        expect: {not_act: learned}
      - say: "Right, I'm off for a pint. See you later."
        expect: {act: goodbye, not_act: learned}
  - speaker: Shona
    day: 2
    turns:
      - say: "It's that loud with the drum kits in the music shop I can't hear myself think."
        expect: {not_act: suggest}
expect_no_knowledge:
  - {problem: "drums in the music shop too loud"}
