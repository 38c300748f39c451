# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Mrs Pemberton teaches about the bagging-area alarm, Dilnoza benefits"
description: "Supermarket self-checkout tills. An over-polite retired headteacher teaches; an Uzbek learner describes the same alarm in her own words; a tipsy office-party man had it too, but it is already sorted."
sessions:
  - speaker: "Mrs Pemberton"
    day: 1
    turns:
      - say: "I do beg your pardon, but this evening is proving rather trying."
        expect: {act: "ask_bothered"}
      - say: "Yes, I'm afraid there is."
        expect: {act: "ask_problem"}
      - say: "The self-checkout keeps saying there is an unexpected item in the bagging area."
        expect: {act: "ask_why"}
      - say: "I won't be able to finish paying for my shopping."
        expect: {act: "ask_solvable"}
      - say: "Yes, I believe so."
        expect: {act: "ask_solution"}
      - say: "By pressing the help button so that an assistant comes to clear it."
        expect: {act: "learned"}
  - speaker: "Dilnoza"
    day: 2
    turns:
      - say: "Excuse me, this pay-yourself machine is shouting 'item in bag area' again and again and I cannot finish."
        expect: {act: "suggest", matches: "assistant"}
      - say: "Rahmat, thank you very much."
        expect: {act: "welcome"}
  - speaker: "Colin"
    day: 3
    turns:
      - say: "Ha, the self-checkout kept on about the bagging area but a nice lady sorted it, all paid now, merry Christmas!"
        expect: {not_act: "suggest", not_matches: "assistant"}
expect_knowledge:
  - {problem: "self-checkout says unexpected item in the bagging area", cause: "won't be able to finish paying", solution: "press the help button so an assistant comes"}
