name: Empty cashpoint; get cashback at the supermarket
description: Blind7 learning suite (written blind, 23 December 2026). A teacher explains the problem, a second person on a later day states it in other words and gets the suggestion; a third person with
  a near miss must not.
sessions:
- speaker: Raj
  day: 1
  turns:
  - say: the cash machine has run out of money
    expect:
      act: ask_why
  - say: I can't pay at the market stall, it's cash only
    expect:
      act: ask_solvable
  - say: 'yes'
    expect:
      act: ask_solution
  - say: get cashback at the supermarket till
    expect:
      act: learned
- speaker: Jack
  day: 2
  turns:
  - say: the ATM's got no cash in it
    expect:
      act: suggest
      matches: cashback
  - say: oh brilliant thanks
    expect:
      act: welcome
- speaker: Holly
  day: 3
  turns:
  - say: I've lost my bank card
    expect:
      not_act: suggest
