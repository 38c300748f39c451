# Sunny exit: the same visitor takes the same way out as in rainy_exit.yaml, but the sun is
# out, so the pre-taught rain knowledge does not apply and the robot suggests nothing.
name: sunny exit
map: ../mall.yaml
weather: sun
day: 1
duration: 40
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
    replies: ["Oh, thank you!"]

checks:
  - {not_said_to: Tina, matches: "."}
  - {not_said_to: Tina, matches: umbrella}
  - {stayed_within: 0.3}
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
