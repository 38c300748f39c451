# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: German visitor teaches where to get pounds when you only have euros
description: 'Setting: currency exchange counter. Teacher is a German learner of English; day 2 an Italian says she has no English money; day 3 the same trouble already solved.'
sessions:
- speaker: Dieter
  day: 1
  turns:
  - say: Ach, this is very annoying.
    expect:
      act: ask_bothered
  - say: Ja, something is bothering me.
    expect:
      act: ask_problem
  - say: I have only euros and no pounds.
    expect:
      act: ask_why
  - say: I cannot pay at the market stalls, they take only pounds in cash.
    expect:
      act: ask_solvable
  - say: Ja, of course.
    expect:
      act: ask_solution
  - say: Change some money at the currency exchange counter on level one.
    expect:
      act: learned
- speaker: Francesca
  day: 2
  turns:
  - say: I don't have English money, only euro in my wallet.
    expect:
      act: suggest
      matches: exchange
  - say: Grazie, thank you.
    expect:
      act: welcome
- speaker: Henrik
  day: 3
  turns:
  - say: I had no pounds this morning but I changed some already, so all good.
    expect:
      not_act: suggest
      not_matches: exchange
expect_knowledge:
- problem: only euros and no pounds
  cause: cannot pay at the market stalls
  solution: change money at the currency exchange counter
