name: An unsolvable problem is kept, and later questions about it are answered honestly
description: >
  Pia is bored and knows why it is a problem, but not how to solve it: the robot sympathizes and
  keeps problem and cause. On day 2 Quinn asks about boredom and hears what is known and that no
  solution is known yet; when Quinn says he is bored, the robot asks for a solution instead of why.
sessions:
  - speaker: Pia
    turns:
      - say: I'm really bored.
        expect: {act: ask_why, text: "I have no solution for this. I am sorry. I would like to understand, why being bored is a problem."}
      - say: I start eating sweets all the time.
        expect: {act: ask_solvable, text: "Is it possible to solve this?"}
      - say: Nope, I'm afraid not.
        expect: {act: sympathize, text: "I am sorry to hear that. I hope it gets better soon."}
  - speaker: Quinn
    day: 2
    turns:
      - say: What can I do when I am bored?
        expect: {act: tell, matches: "do not know how to avoid it yet", not_act: suggest}
      - say: What do you know about being bored?
        expect: {act: tell, matches: "Pia told me"}
      - say: Well, I'm bored.
        expect: {act: ask_solvable, matches: "I know that being bored can make you", not_act: ask_why}
      - say: I don't think so.
        expect: {act: sympathize}
expect_knowledge:
  - {problem: bored, cause: eat sweets}
