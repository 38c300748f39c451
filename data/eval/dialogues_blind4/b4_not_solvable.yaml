name: Nothing to suggest - sold-out trainers cannot be solved, says Zoe
sessions:
  - speaker: Zoe
    turns:
      - say: "They've sold out of the trainers I wanted."
        expect: {act: ask_why}
      - say: "They were for my son's birthday tomorrow."
        expect: {act: ask_solvable}
      - say: "No, not really."
        expect: {not_act: [ask_solution, learned, suggest]}
  - speaker: Ben
    day: 2
    turns:
      - say: "The shop's run out of the trainers I came in for."
        expect: {not_act: suggest}
