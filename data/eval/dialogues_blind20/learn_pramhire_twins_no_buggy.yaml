# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Dad with twins teaches that you can hire a double pram
description: 'Setting: pram hire. Teacher is a dad with twins; day 2 a German mother says she forgot the pushchair; day 3 twins without milk bottles is a different problem.'
sessions:
- speaker: Rob
  day: 1
  turns:
  - say: Oh, brilliant. Just brilliant.
    expect:
      act: ask_bothered
  - say: Yeah, you could say that.
    expect:
      act: ask_problem
  - say: I've got the twins with me and no buggy.
    expect:
      act: ask_why
  - say: My arms are dropping off from carrying them both.
    expect:
      act: ask_solvable
  - say: Yeah, I hope so.
    expect:
      act: ask_solution
  - say: Hire a double pram from the desk on the ground floor.
    expect:
      act: learned
- speaker: Katrin
  day: 2
  turns:
  - say: I am here with my two babies and I have forgotten the pushchair at home.
    expect:
      act: suggest
      matches: pram
  - say: Danke, thank you very much.
    expect:
      act: welcome
- speaker: Marcus
  day: 3
  turns:
  - say: I've got the twins with me and no bottles for their milk.
    expect:
      not_act: suggest
      not_matches: pram
expect_knowledge:
- problem: no buggy
  cause: arms are dropping off
  solution: hire a double pram
