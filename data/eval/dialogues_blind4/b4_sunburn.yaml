name: Maureen teaches aloe vera for sunburn, Kayla (American spelling) benefits
description: A chatty older British teacher opens vaguely and answers with extra words.
sessions:
  - speaker: Maureen
    turns:
      - say: "Oh, it's just been one of those days."
        expect: {act: [ask_bothered, ask_problem]}
      - say: "Yes, I'm sunburnt, love. Fell asleep in the garden."
        expect: {act: ask_why}
      - say: "Well it stings terribly, I can hardly get my cardigan on."
        expect: {act: ask_solvable}
      - say: "Oh yes, I should think so."
        expect: {act: ask_solution}
      - say: "Aloe vera gel. The chemist on the ground floor sells it."
        expect: {act: learned}
  - speaker: Kayla
    day: 2
    turns:
      - say: "I'm so sunburned, my shoulders are bright red"
        expect: {act: suggest, matches: "aloe"}
      - say: "Awesome, thank you so much!"
        expect: {act: welcome}
