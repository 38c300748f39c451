# Blind dialogue suite, blind22 (written 2026-12-24 from the background and the suite format only).
name: "Wang Lei (mainland Chinese learner) teaches resetting a key card at reception; Terry benefits"
description: "Setting: hotel reception attached to the mall. Day 1 Wang Lei (mainland Chinese learner) teaches the problem, its cause and a solution; day 2 Terry (Geordie) says the same problem in other words and must be offered the solution; day 3 Ayesha (Pakistani English) says something alike (near miss: card lost, not card not working) and must not be offered it."
sessions:
  - speaker: "Wang Lei"
    day: 1
    turns:
      - say: "Aiya, so troublesome."
        expect: {act: ask_bothered}
      - say: "Yes, a little."
        expect: {act: ask_problem}
      - say: "My room card is not work, the door cannot open."
        expect: {act: ask_why}
      - say: "I cannot go in my room to rest, my luggage is inside."
        expect: {act: ask_solvable}
      - say: "Yes, I think can."
        expect: {act: ask_solution}
      - say: "Go to the reception desk, they can reset the card for you."
        expect: {act: learned}
  - speaker: "Terry"
    day: 2
    turns:
      - say: "Me key card's packed in, like, the door just flashes red at us."
        expect: {act: suggest, matches: "reset"}
      - say: "Champion, ta very much."
        expect: {act: welcome}
  - speaker: "Ayesha"
    day: 3
    turns:
      - say: "I have lost my room key card somewhere in the mall only."
        expect: {not_act: suggest, not_matches: "reset"}
expect_knowledge:
  - {problem: "room card not working", cause: "cannot go in my room", solution: "reset the card at reception"}
