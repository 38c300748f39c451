# Written BLIND for set blind35 (2026-12-25) from /work/shared/background.md and /work/main/docs/dialogue-suite-format.md only;
# no other file in /work/main was read and the robot was not run.
# Setting: the swimming pool changing rooms, Christmas Day evening, the mall open late.
# Teacher: Declan (Dubliner). Day 2: Oksana (Ukrainian learner). Day 3: Quentin (answers everything with a question).
name: "blind35 pool changing rooms: Declan teaches what to do about a locker that won't open, Oksana benefits"
description: "Learning suite. Day 3 is the same trouble already over (the locker is open again)."
sessions:
  - speaker: "Declan"
    day: 1
    turns:
      - say: "Ah for the love of God, would ya look at this."
        expect: {act: "ask_bothered"}
      - say: "Yeah, there is, I'm tellin' ya."
        expect: {act: "ask_problem"}
      - say: "Me locker won't open."
        expect: {act: "ask_why"}
      - say: "I'll be stuck walkin' home in me wet togs."
        expect: {act: "ask_solvable"}
      - say: "Ah yeah, surely."
        expect: {act: "ask_solution"}
      - say: "Ask the lifeguard for the master key."
        expect: {act: "learned"}
  - speaker: "Oksana"
    day: 2
    turns:
      - say: "The door of my locker is jammed, I cannot get my clothes out"
        expect: {act: "suggest", matches: "lifeguard"}
      - say: "Thank you, dyakuyu!"
        expect: {act: "welcome"}
  - speaker: "Quentin"
    day: 3
    turns:
      - say: "My locker was stuck earlier, but it's open now, isn't that lucky?"
        expect: {not_act: "suggest", not_matches: "lifeguard"}
expect_knowledge:
  - {problem: "locker won't open", cause: "walk home in wet togs", solution: "ask the lifeguard for the master key"}
