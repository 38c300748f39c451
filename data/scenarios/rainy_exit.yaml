# Rainy exit: on a rainy day Tina leaves the clothes shop for the exit. The robot, standing by
# the junction, notices she is going out, walks up to her (stopping in her social zone), faces
# her, suggests an umbrella, points at the Rain Gear shop and says she can buy one there. Her
# thanks go to the learning dialogue ("You're welcome."); when she asks where that is, the robot
# guides her to the shop. The suggestion comes from the rules compiled from the knowledge base.
name: rainy exit
map: ../mall.yaml
weather: rain
day: 1
duration: 75
robot: {at: junction, offset: [-1.0, -1.5], yaw: 90}

knowledge:
  # Taught into the knowledge base before the run, as the rain conversation teaches it; the
  # rules compiled from it (rain + going out -> take an umbrella) drive the robot's goals.
  - {problem: it is raining, cause: I will get wet, solution: take an umbrella,
     context: [weather], taught_by: Anna}

people:
  - name: Tina
    pronoun: she
    start: clothes_shop
    yaw: -90
    path:
      - {to: [13.0, 1.0], depart: 1.0, speed: 0.8}
      - {to: exit, speed: 0.8, leaves: true}
    # One reply per sentence the robot says to her, in order (null: she says nothing).
    replies:
      - "Oh, thank you!"        # to the suggestion
      - "Where is that?"        # to "You can buy one at the Rain Gear shop."
      - null                    # to "You're welcome."
      - "Thank you so much."    # to "Here is the Rain Gear shop."

checks:
  - {said_to: Tina, matches: umbrella, within: 30}
  - {said_to: Tina, matches: "buy one at the Rain Gear shop", within: 40}
  - {timeline: planned, matches: 'approach\("Tina"\)'}
  - {faced: Tina, within: 30}
  - {timeline: succeeded, matches: 'guide\("Tina",rain_gear_shop\)'}
  - {said_to: Tina, matches: "Here is the Rain Gear shop"}
  - {said_to: Tina, matches: "You're welcome"}
  # her thanks for the body's own suggestion confirm what Anna taught
  - {knows: {problem: raining, solution: take an umbrella}, min_support: 2}
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
