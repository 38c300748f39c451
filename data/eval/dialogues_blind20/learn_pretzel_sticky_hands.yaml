# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Scouse shopper teaches what to do about sugary sticky hands at the pretzel stand
description: 'Setting: pretzel stand. Teacher speaks Scouse; day 2 a Mancunian says the same thing with other words; day 3 a nearby trouble (cold hands) must not get the wet-wipe tip.'
sessions:
- speaker: Kayleigh
  day: 1
  turns:
  - say: Ah this is doin' me head in, la.
    expect:
      act: ask_bothered
  - say: Yeah, there is, to be fair.
    expect:
      act: ask_problem
  - say: Me hands are all sticky from the pretzel sugar.
    expect:
      act: ask_why
  - say: I'll get it all over the presents I'm carryin'.
    expect:
      act: ask_solvable
  - say: Yeah, course.
    expect:
      act: ask_solution
  - say: Ask at the pretzel stand for a wet wipe, they keep a packet under the counter.
    expect:
      act: learned
- speaker: Dean
  day: 2
  turns:
  - say: Me fingers are proper tacky after that cinnamon pretzel, it's rank.
    expect:
      act: suggest
      matches: wet wipe
  - say: Nice one, cheers!
    expect:
      act: welcome
- speaker: Olu
  day: 3
  turns:
  - say: My hands are freezing from holding this cold drink.
    expect:
      not_act: suggest
      not_matches: wet wipe
expect_knowledge:
- problem: hands are sticky
  cause: get it all over the presents
  solution: ask for a wet wipe
