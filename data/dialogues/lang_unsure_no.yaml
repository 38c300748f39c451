name: When unsure and told no, nothing is learned
sessions:
  - speaker: Cal
    turns:
      - say: I left my bag in the car.
        expect: {act: ask_bothered, text: "Is that a problem for you?"}
      - say: No, it's fine.
        expect: {act: chat, not_act: ask_why}
expect_no_knowledge:
  - {}
