# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A Zimbabwean answers the solution question with a question back; nothing is learned"
description: "Setting: poster and frame shop. Day 1 Farai (Zimbabwean) runs the learning dialogue up to the solution question, then answers with a question back ('What would you do, robot? You tell me.'), which must not be learned. Day 2 Mick (Sheffield steelworker) has the same problem and must get no suggestion, and the bad answer must not be repeated."
sessions:
  - speaker: "Farai"
    day: 1
    turns:
      - say: "Aah, this is really frustrating, shame."
        expect: {act: ask_bothered}
      - say: "Yes, it is."
        expect: {act: ask_problem}
      - say: "My poster is too big for the frame I bought."
        expect: {act: ask_why}
      - say: "It will crumple up behind the glass."
        expect: {act: ask_solvable}
      - say: "Yes, I'm sure."
        expect: {act: ask_solution}
      - say: "What would you do, robot? You tell me."
        expect: {not_act: learned}
  - speaker: "Mick"
    day: 2
    turns:
      - say: "This print's too large for the frame, it won't go in."
        expect: {not_act: suggest, not_matches: "you tell me"}
expect_no_knowledge:
  - {problem: "poster too big for the frame", solution: "what would you do"}
