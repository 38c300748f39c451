# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: A joke instead of a solution for the broken escalator must not be learned
description: 'Setting: escalator with a toddler. A dad with twins makes a joke rather than giving a fix.'
sessions:
- speaker: Craig
  day: 1
  turns:
  - say: Right. Marvellous. Just marvellous.
    expect:
      act: ask_bothered
  - say: Yeah, you could say that.
    expect:
      act: ask_problem
  - say: The escalator's broken and I've got the double buggy.
    expect:
      act: ask_why
  - say: I can't get the twins up to the toy shop.
    expect:
      act: ask_solvable
  - say: Yeah, I suppose.
    expect:
      act: ask_solution
  - say: Teach them to fly, haha.
    expect:
      not_act: learned
- speaker: Siobhan
  day: 2
  turns:
  - say: The escalator's out of action and I'm stuck at the bottom with a pushchair.
    expect:
      not_act: suggest
      not_matches: fly
expect_no_knowledge:
- problem: escalator is broken
  solution: teach them to fly
