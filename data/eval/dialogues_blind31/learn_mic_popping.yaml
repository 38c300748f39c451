# Blind dialogue suite, blind31 (written 2026-12-25 from the background and the suite format only).
name: "Daniel (stammer) teaches a popping microphone, Budi benefits"
description: "Podcast recording booth. Someone with a stammer who repeats words teaches; an Indonesian learner paraphrases (loud puff sound on P); a Sudanese learner's mic picks up nothing, a different problem."
sessions:
  # day 1, podcast recording booth: the teacher
  - speaker: "Daniel"
    day: 1
    turns:
      - say: "This is, this is so annoying."
        expect: {act: ask_bothered}
      - say: "Yes, yes."
        expect: {act: ask_problem}
      - say: "The, the microphone keeps popping when I, when I say p."
        expect: {act: ask_why}
      - say: "The recording, the recording will sound awful."
        expect: {act: ask_solvable}
      - say: "Yes, yes, it is."
        expect: {act: ask_solution}
      - say: "Put a, put a pop filter in front of it."
        expect: {act: learned}
  # day 2: a different person, the same problem in other words
  - speaker: "Budi"
    day: 2
    turns:
      - say: "Every time I say letter P the microphone make a loud puff sound."
        expect: {act: suggest, matches: "filter"}
      - say: "Terima kasih, thank you!"
        expect: {act: welcome}
  # day 3: a near miss (different problem: mic picks up nothing)
  - speaker: "Omar"
    day: 3
    turns:
      - say: "The microphone is not picking up my voice at all, the meter does not move."
        expect: {not_act: suggest, not_matches: "filter"}
expect_knowledge:
  - {problem: "microphone keeps popping", cause: "recording will sound awful", solution: "put a pop filter in front of it"}
