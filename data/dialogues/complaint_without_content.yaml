name: Complaints without content, and "no" to "bothering you?"
description: >
  "Ugh, this is terrible" has no content: the robot asks whether something is bothering. A "no"
  ends the learning politely; a complaint that names its trouble goes on to "why".
sessions:
  - speaker: Nils
    turns:
      - say: Ugh, this is terrible.
        expect: {act: ask_bothered, text: "Is something bothering you?"}
      - say: Nah, not really.
        expect: {act: chat, text: "Good. Let me know if I can help."}
      - say: "Argh!"
        expect: {act: ask_bothered}
      - say: Well... yeah.
        expect: {act: ask_problem}
      - say: I'm bored.
        expect: {act: ask_why, matches: "why being bored is a problem"}
      - say: I dunno.
        expect: {act: sympathize}
  - speaker: Olga
    turns:
      - say: This is so annoying!!
        expect: {act: ask_bothered}
      - say: The music is way too loud.
        expect: {act: ask_why}
      - say: bye
        expect: {act: goodbye}
expect_no_knowledge:
  - {problem: bored}
