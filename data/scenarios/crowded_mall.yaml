# Crowded mall: the entrance hall is packed, so the social rules forbid the robot to move. Tina
# comes up to it, says hello and that she is going out; the robot, without moving its base,
# faces her, and the learning dialogue answers: a greeting, then (it rains) the umbrella, and the
# body points her to the Rain Gear shop.
name: crowded mall
map: ../mall.yaml
weather: rain
day: 1
duration: 45
robot: {at: entrance_hall, yaw: 90}

knowledge:
  # Taught into the knowledge base before the run, as the rain conversation teaches it; the
  # rules compiled from it (rain + going out -> take an umbrella) drive the robot's goals.
  - {problem: it is raining, cause: I will get wet, solution: take an umbrella,
     context: [weather], taught_by: Anna}

people:
  - name: Tina
    pronoun: she
    start: rain_gear_shop
    yaw: -90
    path:
      - {to: [0.0, 2.2], depart: 2.0, speed: 0.7}
    says:
      - {at: 12, text: "Hello!"}
    # One reply per sentence the robot says to her: the learning dialogue greets her, hears she
    # is going out on a rainy day and suggests the umbrella itself.
    replies: ["I am going out now.", "Thanks, I will!", null, "Bye!"]
  # The crowd: seven people standing or milling around the robot.
  - {name: Ali, start: [-2.6, 1.0], yaw: 0, stops_for_robot: false}
  - {name: Bea, start: [2.6, 1.4], yaw: 180, stops_for_robot: false}
  - name: Cal
    start: [-2.0, -2.2]
    stops_for_robot: false
    loop: true
    path: [{to: [-3.0, -1.0], speed: 0.3}, {to: [-2.0, -2.2], speed: 0.3}]
  - {name: Dee, start: [2.0, -2.6], yaw: 120, stops_for_robot: false}
  - name: Eli
    start: [3.0, -0.3]
    stops_for_robot: false
    loop: true
    path: [{to: [3.2, 1.0], speed: 0.25}, {to: [3.0, -0.3], speed: 0.25}]
  - {name: Fay, start: [-3.0, -0.4], yaw: 0, stops_for_robot: false}
  - {name: Gus, start: [0.3, -3.0], yaw: 90, stops_for_robot: false}

checks:
  - {timeline: perceived, matches: crowded}
  - {said_to: Tina, matches: umbrella, within: 30}
  - {said_to: Tina, matches: "Rain Gear shop", within: 40}
  - {said_to: Tina, matches: "You're welcome"}
  # Her thanks after the dialogue's suggestion confirm Anna's knowledge in the knowledge base.
  - {knows: {problem: it is raining, solution: take an umbrella}, min_support: 2}
  - {stayed_within: 0.3}
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
