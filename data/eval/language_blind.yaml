# Blind part of the language evaluation set (same format as language.yaml): written last and run
# once, never tuned on. Its numbers are the estimate of how the analyser does on new talk.
sections:
  - name: problems (blind)
    category: 1
    expect: {problem: true}
    items:
      - My youngest has been stung by a wasp.
      - I've dropped my earring down the escalator.
      - Our pushchair has a puncture.
      - My contact lens fell out.
      - I think I've been overcharged.
      - The automatic doors won't open.
      - My coffee's gone cold.
      - I've got blisters from these new shoes.
      - The queue is massive.
      - My husband's wandered off again.
      - I'm absolutely boiling.
      - There's water leaking from the ceiling.
      - I can't find the baby changing room.
      - My card got stuck in the machine.
      - I've lost track of my friends.
      - The Wi-Fi isn't working.
      - I'm sopping wet.
      - My nose won't stop running.
      - I've run out of battery.
      - Oh no, the car park's locked.
      - My sandwich is stale.
      - I feel really rough today.
      - I've hurt my back lifting the shopping.
      - We've missed the start of the film.
      - The toilet's blocked.
      - My mum's feeling faint.
      - I'm parched.
      - It's bucketing down.
      - My phone screen's cracked.
      - I can't stop sneezing.
  - name: no problem (blind)
    category: 1
    expect: {problem: false}
    items:
      - We're having a lovely afternoon.
      - The escalator is working fine now.
      - My son got a new bike for his birthday.
      - I just picked up my glasses.
      - This café does great cake.
      - I'm off to the library.
      - We found a parking space straight away.
      - My wife is buying shoes.
      - It's warm and sunny.
      - I'm not in a hurry.
      - The queue was short today.
      - I'm happy with my new coat.
      - My phone is working again.
      - The kids are playing nicely.
      - I've had my lunch already.
      - The music in here is lovely.
      - I got a bargain.
      - Thanks for your help earlier.
      - I'll see you next week.
      - My husband likes the rain.
  - name: concept and person (blind)
    category: 2
    items:
      - {say: "My sister is freezing cold.", meets: "I'm freezing.", about: "my sister", problem: true}
      - {say: "My boy's starving.", meets: "I'm hungry.", problem: true}
      - {say: "We're shattered.", meets: "I'm tired.", problem: true}
      - {say: "I've misplaced my car keys.", meets: "I lost my car keys.", problem: true}
      - {say: "I can't find my car keys anywhere.", meets: "I can't find my car keys.", problem: true, polarity: neg}
      - {say: "I've got a rotten cold.", meets: "I have a cold.", problem: true}
  - name: slots (blind)
    category: 5
    slots:
      - {problem: "My coffee's gone cold.", answer: "Ask for a new one.", slot: none}
      - {problem: "My coffee's gone cold.", answer: "I won't enjoy it.", slot: cause}
      - {problem: "I've got blisters.", answer: "I can't walk properly.", slot: cause}
      - {problem: "I've got blisters.", cause: "I can't walk properly.", answer: "Buy plasters at the chemist.", slot: solution}
      - {problem: "I've got blisters.", cause: "I can't walk properly.", answer: "My shoes were cheap.", slot: none}
      - {problem: "The toilet's blocked.", cause: "Nobody can use it.", answer: "Tell the cleaners.", slot: solution}
      - {problem: "The toilet's blocked.", cause: "Nobody can use it.", answer: "It happened last week too.", slot: none}
