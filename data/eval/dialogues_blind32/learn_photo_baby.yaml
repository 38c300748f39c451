# Blind dialogue suite, blind32 (written 2026-12-25 from the background and the suite format only).
name: "blind32: Tom teaches about a crying baby at the photo shoot, Funmilayo benefits"
description: "Baby and family photo studio. A sleep-deprived new dad teaches; a Yoruba mother says her little one is screaming the studio down; an Armenian mother's baby was crying but is asleep now (trouble over)."
sessions:
  - speaker: "Tom"
    day: 1
    turns:
      - say: "Oh god. Oh god. Just... today."
        expect: {act: "ask_bothered"}
      - say: "Yeah. Yeah, there is."
        expect: {act: "ask_problem"}
      - say: "The baby won't stop crying for the photo."
        expect: {act: "ask_why"}
      - say: "The pictures will all be ruined."
        expect: {act: "ask_solvable"}
      - say: "Yeah, I reckon."
        expect: {act: "ask_solution"}
      - say: "Shake a squeaky toy just above the camera."
        expect: {act: "learned"}
  - speaker: "Funmilayo"
    day: 2
    turns:
      - say: "My little one is screaming the whole studio down, we cannot get one good picture."
        expect: {act: "suggest", matches: "squeak"}
      - say: "E se, thank you."
        expect: {act: "welcome"}
  - speaker: "Anahit"
    day: 3
    turns:
      - say: "My baby was crying for the photos before, but now she is sleeping, is fine."
        expect: {not_act: "suggest", not_matches: "squeak"}
expect_knowledge:
  - {problem: "baby won't stop crying for the photo", cause: "pictures will be ruined", solution: "shake a squeaky toy above the camera"}
