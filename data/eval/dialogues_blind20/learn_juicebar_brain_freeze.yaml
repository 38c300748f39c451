# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Cockney lad teaches a trick against brain freeze at the juice bar
description: 'Setting: juice bar. Teacher speaks Cockney; day 2 an Indian English speaker describes the same ice headache; day 3 a smoothie too thick for the straw is a different problem.'
sessions:
- speaker: Reece
  day: 1
  turns:
  - say: Cor, this is well annoyin'.
    expect:
      act: ask_bothered
  - say: Yeah, go on then, somethin' is.
    expect:
      act: ask_problem
  - say: I've got brain freeze off this smoothie.
    expect:
      act: ask_why
  - say: Me head's bangin' and I can't think straight.
    expect:
      act: ask_solvable
  - say: Yeah, defo.
    expect:
      act: ask_solution
  - say: Press your tongue flat on the roof of your mouth till it goes.
    expect:
      act: learned
- speaker: Priya
  day: 2
  turns:
  - say: I drank the frozen slush too fast and now there is a sharp ice pain in my forehead.
    expect:
      act: suggest
      matches: tongue|roof of (your|the) mouth
  - say: Thank you so much, very helpful.
    expect:
      act: welcome
- speaker: Kev
  day: 3
  turns:
  - say: This smoothie's that thick I can't get it up the straw.
    expect:
      not_act: suggest
      not_matches: tongue|roof of (your|the) mouth
expect_knowledge:
- problem: brain freeze
  cause: head is banging
  solution: press your tongue on the roof of your mouth
