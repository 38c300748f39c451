# The freezing conversation, held in the mall, with the real learning dialogue.
#
# The robot knows nothing yet. Max, standing at the mouth of the north corridor, grumbles "It
# is so Annoying."; the robot walks up to him (stopping in his social zone), faces him, and the
# learning dialogue takes over: each of his lines goes to the mind, and the body says each reply,
# until Max has taught it that freezing makes one get cold and that wearing a coat avoids it
# ("OK, good to know."). Max goes into the Rain Gear shop. Later Tina, coming from the Rain Gear shop, says "I am
# freezing."; the robot walks up to her and answers from what Max taught: "In order to avoid
# getting cold, you should wear a coat.", and points her to the Clothes shop. Asked what it is
# doing, it narrates its plan; her thanks confirm the knowledge (support 2: Max and Tina).
#
# `apprentice chat --sim` on this file mutes the scripted lines: at the start the robot faces
# Max, so what is typed is said by Max.
name: freezing talk
map: ../mall.yaml
weather: sun
day: 2
duration: 75
robot: {at: entrance_hall, yaw: 0}

knowledge: []  # Max teaches it in the scenario

people:
  - name: Max
    pronoun: he
    start: [4.8, 0.9]
    yaw: 180
    says:
      - {at: 1, text: "It is so Annoying."}
    # Each reply follows the robot's next sentence to him.
    replies: ["Yes.", "It is freezing.", "I will get cold.", "Yes.", "By wearing a coat."]
    # Then he goes shopping at the Rain Gear shop (away from the exit: he is not going out).
    path:
      - {to: [0.8, 4.2], depart: 34, speed: 0.9}
      - {to: [1.2, 6.4], speed: 0.9}
  - name: Tina
    pronoun: she
    start: [-1.5, 6.0]
    yaw: -90
    path:
      - {to: [-1.2, 3.6], depart: 36, speed: 0.7}
    says:
      - {at: 42, text: "I am freezing."}
    # Her question comes while the robot points; the thanks follow its next sentence.
    replies: ["What are you doing?", "Thank you."]

checks:
  - {timeline: heard, matches: 'Max: "It is so Annoying."'}
  - {timeline: planned, matches: 'approach\("Max"\), face\("Max"\)'}
  - {faced: Max, within: 10}
  - {said_to: Max, matches: "^to Max: .Is something bothering you\\?.$", within: 10}
  - {said_to: Max, matches: "I would like to understand, why freezing is a problem"}
  - {said_to: Max, matches: "OK, good to know", within: 40}
  - {knows: {problem: it is freezing, cause: I will get cold, solution: by wearing a coat}}
  - {timeline: heard, matches: 'Tina: "I am freezing."'}
  - {timeline: planned, matches: 'approach\("Tina"\), face\("Tina"\)'}
  - {faced: Tina}
  - {said_to: Tina, matches: "In order to avoid getting cold, you should wear a coat\\.", within: 60}
  - {said_to: Tina, matches: "I am (pointing|telling)|Then I will"}
  - {said_to: Tina, matches: "buy one at the Clothes shop"}
  - {said_to: Tina, matches: "You're welcome"}
  - {knows: {problem: freezing, cause: get cold, solution: wear a coat}, min_support: 2}
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
