# Blind dialogue suite, blind23 (written 2026-12-24 from the background and the suite format only).
name: "Hemi teaches that a thirsty dog gets a water bowl from the counter; Beau benefits"
description: >
  Dog-friendly cafe. Day 1 Hemi (New Zealand) teaches: his dog is thirsty; she'll overheat, she's
  panting heaps; ask at the counter for a water bowl.
  Day 2 Beau (American Southern) says his hound is parched and must be told about the water bowl.
  Day 3 Selin, a Turkish learner, has a hungry dog, not a thirsty one: no water bowl suggestion.
sessions:
  - speaker: "Hemi"
    day: 1
    turns:
      - say: "Honestly, what a morning, eh."
        expect: {act: "ask_bothered"}
      - say: "Yeah, eh."
        expect: {act: "ask_problem"}
      - say: "My dog is thirsty."
        expect: {act: "ask_why"}
      - say: "She'll overheat, she's panting heaps."
        expect: {act: "ask_solvable"}
      - say: "Yeah, easy."
        expect: {act: "ask_solution"}
      - say: "Ask at the counter for a water bowl."
        expect: {act: "learned"}
  - speaker: "Beau"
    day: 2
    turns:
      - say: "My old hound's plumb parched, got his tongue hangin' out to here."
        expect: {act: "suggest", matches: "bowl"}
      - say: "Much obliged, thank you."
        expect: {act: "welcome"}
  - speaker: "Selin"
    day: 3
    turns:
      - say: "My dog is hungry, he is begging for my cake all the time."
        expect: {not_act: "suggest", not_matches: "bowl"}
expect_knowledge:
  - {problem: "dog thirsty", cause: "overheat", solution: "ask at the counter for a water bowl"}
