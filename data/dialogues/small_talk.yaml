name: Greetings, small talk, thanks and goodbye
description: >
  Social formulas in many wordings get short chat replies, thanks get "You're welcome.", and a
  goodbye ends the conversation. Nothing is learned from small talk.
sessions:
  - speaker: Tom
    turns:
      - say: Hello there!
        expect: {act: chat, text: "Hello! How can I help you?"}
      - say: how's it going?
        expect: {act: chat, text: "I am fine, thank you. I am here to learn and to help."}
      - say: Who are you, anyway?
        expect: {act: chat, matches: "Apprentice"}
      - say: What can you do?
        expect: {act: chat, matches: "Tell me about a problem"}
      - say: What are you doing?
        expect: {act: chat}
      - say: Nice weather today.
        expect: {act: chat, not_act: [ask_why, ask_bothered]}
      - say: thx
        expect: {act: welcome, text: "You're welcome."}
      - say: Okay, see you later!
        expect: {act: goodbye, text: "Goodbye! Take care."}
  - speaker: Uma
    day: 2
    turns:
      - say: Hey
        expect: {act: chat}
      - say: Thank you so much.
        expect: {act: welcome}
      - say: Good night.
        expect: {act: goodbye}
expect_no_knowledge:
  - {}
