name: Dead phone battery, taught with extra words, asked again as "out of juice"
sessions:
  - speaker: Gareth
    turns:
      - say: Ugh, my phone's nearly dead.
        expect: {act: ask_why}
      - say: Well I won't be able to ring my wife to pick me up, will I.
        expect: {act: ask_solvable}
      - say: "Yes of course"
        expect: {act: ask_solution}
      - say: You can charge it at the charging lockers by the info desk.
        expect: {act: learned}
  - speaker: Jess
    day: 3
    turns:
      - say: My mobile is out of juice 😩
        expect: {act: suggest, matches: "charg"}
      - say: Oh brilliant, thank you
        expect: {act: welcome}
expect_knowledge:
  - {solution: charge it at the charging lockers by the info desk}
