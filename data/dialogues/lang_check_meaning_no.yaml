name: "\"Do you mean like being cold?\" - no, so it is a new problem, and nothing is stored"
description: >
  The robot checks, offering the known solution on that condition; a no makes the phrase a
  problem of its own: the robot asks why, as with any new problem, and
  learns nothing about what the words mean, so the next person is asked again. A problem that
  is close to nothing known (tired, when only cold is known) and an unrelated one (a late train)
  are never checked.
knowledge:
  - {problem: I am cold, cause: I will get ill, solution: drink a hot tea, taught_by: Eli}
sessions:
  - speaker: Cy
    turns:
      - say: I feel shivery.
        expect: {act: [check_meaning, suggest], text: "Do you mean like being cold? If so, in order to avoid getting ill, you should drink a hot tea."}
      - say: "No."
        expect: {act: ask_why, not_act: suggest, matches: "why feeling shivery is a problem"}
      - say: I might have a fever.
        expect: {act: ask_solvable}
      - say: "Yes."
        expect: {act: ask_solution}
      - say: See a doctor.
        expect: {act: learned}
  - speaker: Dee
    day: 2
    turns:
      - say: I feel shivery.
        expect: {act: suggest, not_act: check_meaning, solution: see a doctor}
      - say: Thanks.
        expect: {act: welcome}
      - say: I'm so tired.
        expect: {act: ask_why, not_act: check_meaning}
      - say: "No idea."
        expect: {not_act: check_meaning}
      - say: The train is late.
        expect: {not_act: [check_meaning, suggest]}
expect_knowledge:
  - {problem: feel shivery, cause: I might have a fever, solution: see a doctor}
  - {problem: I am cold, cause: I will get ill, solution: drink a hot tea}
