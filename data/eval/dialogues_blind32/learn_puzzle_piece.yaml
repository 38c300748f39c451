# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Iñaki teaches about a missing jigsaw piece, Agnes benefits"
description: "Jigsaw and puzzle shop. A Basque speaker teaches; a Dundee grandmother says one bit is not in the box; a sleep-deprived new dad has found the missing piece (trouble over)."
sessions:
  - speaker: "Iñaki"
    day: 1
    turns:
      - say: "Agh, this Christmas, what can I say."
        expect: {act: "ask_bothered"}
      - say: "Bai, yes, there is one thing."
        expect: {act: "ask_problem"}
      - say: "A piece is missing from our jigsaw."
        expect: {act: "ask_why"}
      - say: "We can never finish the picture."
        expect: {act: "ask_solvable"}
      - say: "Yes, I think so."
        expect: {act: "ask_solution"}
      - say: "Write to the maker and they send a replacement piece for free."
        expect: {act: "learned"}
  - speaker: "Agnes"
    day: 2
    turns:
      - say: "We've done the whole thoosand-bit one o' the Tay Bridge and there's a gap, one wee bittie's no in the box."
        expect: {act: "suggest", matches: "replacement"}
      - say: "Oh that's braw, ta."
        expect: {act: "welcome"}
  - speaker: "Tom"
    day: 3
    turns:
      - say: "Found the missing jigsaw piece, the baby had it in her mouth the whole time, all sorted now."
        expect: {not_act: "suggest", not_matches: "replacement"}
expect_knowledge:
  - {problem: "piece missing from our jigsaw", cause: "never finish the picture", solution: "write to the maker for a replacement piece"}
