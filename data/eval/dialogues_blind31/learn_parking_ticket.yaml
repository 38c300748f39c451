# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Gaz teaches a lost parking ticket, Jessie benefits"
description: "Car park pay station. A Nottingham bus driver teaches; a Glasgow pensioner paraphrases in Scots (cannae find, went missin'); a Sri Lankan learner found the ticket after all, trouble over."
sessions:
  # day 1, car park pay station: the teacher
  - speaker: "Gaz"
    day: 1
    turns:
      - say: "Ey up, this is doin' me 'ead in."
        expect: {act: ask_bothered}
      - say: "Yeah, it is, duck."
        expect: {act: ask_problem}
      - say: "I've lost me parking ticket."
        expect: {act: ask_why}
      - say: "I can't get out the car park."
        expect: {act: ask_solvable}
      - say: "Yeah, course."
        expect: {act: ask_solution}
      - say: "Pay the lost ticket fee at the concierge desk."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Jessie"
    day: 2
    turns:
      - say: "Ah cannae find ma car park ticket anywhere, it's went missin'."
        expect: {act: suggest, matches: "concierge"}
      - say: "Oh, cheers, son, that's gey kind."
        expect: {act: welcome}
  # day 3: a near miss (same trouble, already over)
  - speaker: "Anjali"
    day: 3
    turns:
      - say: "I thought I lost my parking ticket but it was in my coat pocket all along."
        expect: {not_act: suggest, not_matches: "concierge"}
expect_knowledge:
  - {problem: "lost parking ticket", cause: "can't get out the car park", solution: "pay the lost ticket fee at the concierge desk"}
