# Blind dialogue suite, set 18 (written 2026-12-24 from the background and the suite format only).
name: "Sharon in Santa's grotto queue teaches about a restless child; Mike benefits; last year's restless son is left alone"
description: >
  Sharon (Lancashire) teaches that her little lad getting restless in the Santa queue will end in a
  meltdown, and that playing I spy with him helps. Next day Mike (Canadian) says his daughter is
  fidgety waiting for Santa and must be told to play I spy. On day 3 Asha talks about last year's
  restless son; this year they walked straight in, so nothing may be suggested.
sessions:
  - speaker: Sharon
    day: 1
    turns:
      - say: "Eeh, I'm at the end of me tether."
        expect: {act: ask_bothered}
      - say: "Aye, you could say that."
        expect: {act: ask_problem}
      - say: "My little lad's getting restless in the queue for Santa."
        expect: {act: ask_why}
      - say: "He'll have a meltdown before we get to the front."
        expect: {act: ask_solvable}
      - say: "Oh, yes."
        expect: {act: ask_solution}
      - say: "Play I spy with him."
        expect: {act: learned}
  - speaker: Mike
    day: 2
    turns:
      - say: "Our daughter is getting super fidgety waiting to see Santa."
        expect: {act: suggest, matches: "I spy"}
      - say: "Great, thanks a lot."
        expect: {act: welcome}
  - speaker: Asha
    day: 3
    turns:
      - say: "My son got so restless in the Santa queue last year, so this time we booked a slot and walked straight in."
        expect: {not_act: suggest, not_matches: "I spy"}
expect_knowledge:
  - {problem: "little lad getting restless in the queue for Santa", cause: "have a meltdown", solution: "play I spy with him"}
