# Rainy exit: on a rainy day Tina leaves the clothes shop for the exit. The robot, standing by
# the junction, notices she is going out, walks up to her (stopping in her social zone), faces
# her, suggests an umbrella, points at the Rain Gear shop and says she can buy one there. When
# she asks where that is, it guides her to the shop.
name: rainy exit
map: ../mall.yaml
weather: rain
day: 1
duration: 75
robot: {at: junction, offset: [-1.0, -1.5], yaw: 90}

knowledge:
  # Pre-taught as the rain conversation would teach it (the real knowledge base comes later).
  - problem: rain
    cause: getting wet
    solution: take an umbrella
    context: {weather: rain, activity: going_out}

people:
  - name: Tina
    pronoun: she
    start: clothes_shop
    yaw: -90
    path:
      - {to: [13.0, 1.0], depart: 1.0, speed: 0.8}
      - {to: exit, speed: 0.8, leaves: true}
    replies:
      - "Oh, thank you!"
      - "Where is that?"
      - "Thank you so much."

checks:
  - {said_to: Tina, matches: umbrella, within: 30}
  - {said_to: Tina, matches: "buy one at the Rain Gear shop", within: 40}
  - {timeline: planned, matches: 'approach\("Tina"\)'}
  - {faced: Tina, within: 30}
  - {timeline: succeeded, matches: 'guide\("Tina",rain_gear_shop\)'}
  - {said_to: Tina, matches: "Here is the Rain Gear shop"}
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
