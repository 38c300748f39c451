name: Fiona's hay fever, Kwame's hayfever playing up
sessions:
  - speaker: Fiona
    turns:
      - say: "My hay fever is horrendous today."
        expect: {act: ask_why}
      - say: "I can't stop sneezing and my eyes are streaming."
        expect: {act: ask_solvable}
      - say: "Yes"
        expect: {act: ask_solution}
      - say: "Take an antihistamine, Boots sells them."
        expect: {act: learned}
  - speaker: Kwame
    day: 4
    turns:
      - say: "My hayfever's playing up something rotten."
        expect: {act: suggest, matches: "antihistamine"}
      - say: "Cheers, I'll pop in."
        expect: {act: welcome}
