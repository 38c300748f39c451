# Blind dialogue suite, blind29 (written 2026-12-25 from the background and the suite format only).
name: Youssef teaches turning the mic away from the speaker, Amy benefits
description: >
  Karaoke booths. Day 1 a Moroccan speaker (French-influenced English) teaches that the
  microphone makes a horrible whistle that hurts everybody's ears, and that you turn it away
  from the speaker. Day 2 a shy person under-says it ("sort of... squealing? a bit"). Day 3 a
  stroppy customer's microphone does not work at all: a different problem.
sessions:
  - speaker: Youssef
    day: 1
    turns:
      - say: "Pff, it is very annoying, this."
        expect: {act: ask_bothered}
      - say: "Yes, there is something, actually."
        expect: {act: ask_problem}
      - say: "The microphone is making a horrible whistle."
        expect: {act: ask_why}
      - say: "It hurts the ears of everybody."
        expect: {act: ask_solvable}
      - say: "Yes, I think."
        expect: {act: ask_solution}
      - say: "Turn the microphone away from the speaker."
        expect: {act: learned}
  - speaker: Amy
    day: 2
    turns:
      - say: "um, sorry, the mic's sort of... squealing? a bit."
        expect: {act: suggest, matches: "away from"}
      - say: "oh. thanks."
        expect: {act: welcome}
  - speaker: Brenda
    day: 3
    turns:
      - say: "This microphone doesn't work at all, nobody can hear me sing, it's a joke."
        expect: {not_act: suggest, not_matches: "away from"}
expect_knowledge:
  - {problem: "microphone is making a horrible whistle", cause: "hurts everybody's ears", solution: "turn the microphone away from the speaker"}
