# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: A non-answer instead of a solution for running out of wrapping paper must not be learned
description: 'Setting: Christmas Eve wrapping-paper rush. A voice-to-text user (homophones, no apostrophes) gives no real answer.'
sessions:
- speaker: Shaz
  day: 1
  turns:
  - say: honestly christmas eve is a nightmare
    expect:
      act: ask_bothered
  - say: yes their is
    expect:
      act: ask_problem
  - say: I've run out of wrapping paper
    expect:
      act: ask_why
  - say: the presents wont be rapped for tomorrow morning
    expect:
      act: ask_solvable
  - say: yeah I guess
    expect:
      act: ask_solution
  - say: no idea to be honest, I'm just saying
    expect:
      not_act: learned
- speaker: Colin
  day: 2
  turns:
  - say: theres no wrapping paper left anywear and I've still got loads to wrap
    expect:
      not_act: suggest
      not_matches: no idea|just saying
expect_no_knowledge:
- problem: run out of wrapping paper
  solution: no idea
