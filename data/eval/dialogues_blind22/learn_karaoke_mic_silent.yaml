# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Yuki (Japanese learner) teaches changing the mic batteries; Jamie benefits"
description: "Setting: karaoke booth. Day 1 Yuki (Japanese learner) teaches the problem, its cause and a solution; day 2 Jamie (Glaswegian) says the same problem in other words and must be offered the solution; day 3 Chloe (bride-to-be) says something alike (near miss: mic too loud, not silent) and must not be offered it."
sessions:
  - speaker: "Yuki"
    day: 1
    turns:
      - say: "Ahh, this is very... how to say... annoying."
        expect: {act: ask_bothered}
      - say: "Yes, yes."
        expect: {act: ask_problem}
      - say: "The microphone has no sound, I sing but nobody hear me."
        expect: {act: ask_why}
      - say: "My friends cannot hear me and the song is wasted."
        expect: {act: ask_solvable}
      - say: "Yes, maybe."
        expect: {act: ask_solution}
      - say: "Change the batteries, there are new ones in the drawer under the screen."
        expect: {act: learned}
  - speaker: "Jamie"
    day: 2
    turns:
      - say: "This mic's deid, I'm singin ma heart oot and naebody can hear a thing."
        expect: {act: suggest, matches: "batter"}
      - say: "Pure brilliant, cheers."
        expect: {act: welcome}
  - speaker: "Chloe"
    day: 3
    turns:
      - say: "The microphone's way too loud, it keeps screeching with feedback."
        expect: {not_act: suggest, not_matches: "batter"}
expect_knowledge:
  - {problem: "microphone has no sound", cause: "friends cannot hear me", solution: "change the batteries"}
