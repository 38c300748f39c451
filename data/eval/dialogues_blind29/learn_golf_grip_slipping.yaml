# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Dazza teaches a golf glove for slipping hands, Desmond benefits
description: >
  Golf simulator. Day 1 a Queensland tradie teaches that his hands keep slipping on the club,
  so the ball goes sideways, and that you wear a golf glove. Day 2 a Barbadian says the club
  keeps sliding out of his hands. Day 3 a German speaker says the rubber grip of the club is
  coming off: the club is damaged, not the hands slipping.
sessions:
  - speaker: Dazza
    day: 1
    turns:
      - say: "Strewth, this is doin' me head in."
        expect: {act: ask_bothered}
      - say: "Yeah mate, too right."
        expect: {act: ask_problem}
      - say: "Me hands keep slippin' on the club."
        expect: {act: ask_why}
      - say: "The ball goes sideways every shot."
        expect: {act: ask_solvable}
      - say: "Yeah, reckon so."
        expect: {act: ask_solution}
      - say: "Wear a golf glove, mate."
        expect: {act: learned}
  - speaker: Desmond
    day: 2
    turns:
      - say: "De club keep sliding out mih hands every swing, man."
        expect: {act: suggest, matches: "glove"}
      - say: "Thanks, boss, much appreciated."
        expect: {act: welcome}
  - speaker: Heike
    day: 3
    turns:
      - say: "The rubber grip on this club is coming off in my hand."
        expect: {not_act: suggest, not_matches: "glove"}
expect_knowledge:
  - {problem: "hands keep slipping on the club", cause: "the ball goes sideways", solution: "wear a golf glove"}
