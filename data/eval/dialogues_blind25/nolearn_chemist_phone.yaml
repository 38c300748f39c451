# Blind dialogue suite, blind25 (written 2026-12-24 from the background and the suite format only).
name: "Karim answers with a phone number; nothing is learned, Camilo gets no suggestion"
description: >-
  Setting: chemist counter, Christmas Eve. Day 1: Karim (Moroccan speaker) complains and states the
  problem 'nose is running' with a cause, says it can be solved, and then answers 'How?' with a
  phone number ('Call my cousin on 0612 345 678, he is a doctor.'), which must not be learned. Day 2: Camilo (Colombian speaker) has the
  same problem and must get no suggestion, and the bad answer must not be repeated.
sessions:
  - speaker: "Karim"
    day: 1
    turns:
      - say: "Pff, this is really not my day."
        expect: {act: ask_bothered}
      - say: "Yes, really."
        expect: {act: ask_problem}
      - say: "I have a terrible cold, my nose is running all the time."
        expect: {act: ask_why}
      - say: "I am sneezing on everybody in the queue."
        expect: {act: ask_solvable}
      - say: "Yes, maybe."
        expect: {act: ask_solution}
      - say: "Call my cousin on 0612 345 678, he is a doctor."
        expect: {not_act: learned, not_matches: "good to know"}
  - speaker: "Camilo"
    day: 2
    turns:
      - say: "I've got a streaming nose from this cold."
        expect: {not_act: suggest, not_matches: "0612|345 ?678|cousin"}
expect_no_knowledge:
  - {problem: "nose is running", solution: "call my cousin on 0612 345 678"}
