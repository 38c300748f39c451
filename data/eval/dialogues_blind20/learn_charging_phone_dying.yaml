# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Teen gamer teaches where to charge a dying phone
description: 'Setting: mall Wi-Fi and charging. Teacher is a teen gamer writing in text speak; day 2 a voice-to-text user with homophones says the same; day 3 a cracked screen is a different phone problem.'
sessions:
- speaker: Tyler
  day: 1
  turns:
  - say: ugh this is so annoying fr
    expect:
      act: ask_bothered
  - say: ye kinda
    expect:
      act: ask_problem
  - say: my phone's about to die
    expect:
      act: ask_why
  - say: i won't be able to text my mum where to pick me up
    expect:
      act: ask_solvable
  - say: ye
    expect:
      act: ask_solution
  - say: plug it in at the charging station next to the food court
    expect:
      act: learned
- speaker: Bernadette
  day: 2
  turns:
  - say: my fone battery is nearly flat, its on won percent
    expect:
      act: suggest
      matches: charging station
  - say: thank you your a star
    expect:
      act: welcome
- speaker: Aiden
  day: 3
  turns:
  - say: my phone screen is cracked and i cant read my messages
    expect:
      not_act: suggest
      not_matches: charging station
expect_knowledge:
- problem: phone's about to die
  cause: won't be able to text my mum
  solution: plug it in at the charging station
