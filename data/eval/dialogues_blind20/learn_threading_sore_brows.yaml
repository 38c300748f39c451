# Blind dialogue suite, blind20 (written 2026-12-24 from the background and the suite format only).
name: Mancunian teaches what soothes red eyebrows after threading
description: 'Setting: eyebrow threading kiosk. Teacher speaks Manchester; day 2 a Nigerian speaker says the brows are burning; day 3 the same trouble already over must not get the tip.'
sessions:
- speaker: Jade
  day: 1
  turns:
  - say: Honestly, it's one thing after another today.
    expect:
      act: ask_bothered
  - say: Yeah, a bit, like.
    expect:
      act: ask_problem
  - say: Me eyebrows are all red and sore after the threading.
    expect:
      act: ask_why
  - say: I'll look a right state at me work Christmas do tonight.
    expect:
      act: ask_solvable
  - say: Yeah, I think so.
    expect:
      act: ask_solution
  - say: Put some aloe vera on them, the chemist next door sells it.
    expect:
      act: learned
- speaker: Chiamaka
  day: 2
  turns:
  - say: My brows are burning and swollen since the thread lady finished with me.
    expect:
      act: suggest
      matches: aloe
  - say: Thank you o, God bless.
    expect:
      act: welcome
- speaker: Lauren
  day: 3
  turns:
  - say: My eyebrows were red after threading but it's all calmed down now, they look great.
    expect:
      not_act: suggest
      not_matches: aloe
expect_knowledge:
- problem: eyebrows are red and sore
  cause: look a state at the Christmas do
  solution: put aloe vera on them
