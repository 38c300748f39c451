# Blind dialogue suite, blind21 (written 2026-12-24 from the background and the suite format only).
name: "blind21: Bazza teaches about straw making me sneeze at the Santa's reindeer petting pen, Hodan benefits"
description: "Setting: Santa's reindeer petting pen. Teacher Bazza (Australian) on day 1; Hodan (Somali learner of English) states the same problem in other words on day 2; Oliver (child of eight) on day 3 is a near miss: different trouble at the same pen (smell, sickness)."
sessions:
  - speaker: "Bazza"
    turns:
      - say: "Ugh, this is doing my head in, mate."
        expect: {act: ask_bothered}
      - say: "Yeah, too right."
        expect: {act: ask_problem}
      - say: "All this straw is making me sneeze."
        expect: {act: ask_why}
      - say: "My eyes go all puffy and I can't even see the reindeer."
        expect: {act: ask_solvable}
      - say: "Yep, reckon so."
        expect: {act: ask_solution}
      - say: "Take a hay fever tablet, the chemist by the entrance sells them."
        expect: {act: learned}
  - speaker: "Hodan"
    day: 2
    turns:
      - say: "This hay make me sneezing and sneezing, I cannot stop."
        expect: {act: suggest, matches: "hay ?fever"}
      - say: "Thank you very much."
        expect: {act: welcome}
  - speaker: "Oliver"
    day: 3
    turns:
      - say: "The reindeer smell really stinky and it makes me feel sick."
        expect: {not_act: suggest, not_matches: "hay ?fever"}
expect_knowledge:
  - {problem: "straw making me sneeze", cause: "eyes go puffy", solution: "take a hay fever tablet"}
