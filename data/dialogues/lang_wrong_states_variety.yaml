name: Wrong states from structure (delayed, stolen, stuck, no toilet paper)
sessions:
  - speaker: Cat
    turns:
      - say: My flight is delayed.
        expect: {act: ask_why}
  - speaker: Dee
    turns:
      - say: My bag was stolen.
        expect: {act: ask_why}
  - speaker: Ed
    turns:
      - say: The door is stuck.
        expect: {act: ask_why}
  - speaker: Flo
    turns:
      - say: There's no toilet paper.
        expect: {act: ask_why}
  - speaker: Gil
    turns:
      - say: I'm out of cash.
        expect: {act: ask_why}
