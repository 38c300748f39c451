name: A goodbye at the end of a sentence stops the lesson, and nothing half-said is learned
sessions:
  - speaker: Lauren
    turns:
      - say: The queue at the tills is ridiculous.
        expect: {act: ask_why}
      - say: I'll miss my bus.
        expect: {act: ask_solvable}
      - say: "oh sod it, that's my bus, gotta run, bye!"
        expect: {act: goodbye, not_act: learned}
  - speaker: Mo
    day: 2
    turns:
      - say: The queue at the tills is ridiculous.
        expect: {not_act: suggest}
