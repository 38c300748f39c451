# Blind dialogue suite, blind30 (written 2026-12-25 from the background and the suite format only).
name: "A Greek learner teaches cleaning a crackling record; a bored teenager benefits"
description: "Setting: vinyl record shop. Day 1 Nikos (Greek learner) teaches, in the pattern of the background's first conversation: problem 'record crackling', cause 'cannot enjoy the music', solution 'clean it with a carbon fibre brush'. Day 2 Tyler (bored teenager) states the same problem in other words and must get the suggestion. Day 3 Eleni (Greek learner) has a near miss (the same trouble, already over) and must not get it."
sessions:
  - speaker: "Nikos"
    day: 1
    turns:
      - say: "I am so disappointed, really."
        expect: {act: ask_bothered}
      - say: "Yes, a little bit."
        expect: {act: ask_problem}
      - say: "My record is crackling all the time."
        expect: {act: ask_why}
      - say: "I cannot enjoy the music, only noise."
        expect: {act: ask_solvable}
      - say: "Yes, I think so."
        expect: {act: ask_solution}
      - say: "Clean it with a carbon fibre brush before you play it."
        expect: {act: learned}
  - speaker: "Tyler"
    day: 2
    turns:
      - say: "my vinyl sounds all crackly"
        expect: {act: suggest, matches: "brush|carbon"}
      - say: "ta"
        expect: {act: welcome}
  - speaker: "Eleni"
    day: 3
    turns:
      - say: "Yesterday my record was crackling but I clean it and now it is perfect."
        expect: {not_act: suggest, not_matches: "brush|carbon"}
expect_knowledge:
  - {problem: "record crackling", cause: "cannot enjoy the music", solution: "clean it with a carbon fibre brush"}
