# Blocked corridor: it rains and Tina, at the cafe, is on her way out. The robot sets off from
# the entrance hall along the shorter north corridor, finds it blocked by a group of people
# chatting in it, reports blocked(corridor_a,junction), and replans through the south corridor.
name: blocked corridor
map: ../mall.yaml
weather: rain
day: 1
duration: 80
robot: {at: entrance_hall, offset: [0.5, -0.3], yaw: 0}

knowledge:
  # Taught into the knowledge base before the run, as the rain conversation teaches it; the
  # rules compiled from it (rain + going out -> take an umbrella) drive the robot's goals.
  - {problem: it is raining, cause: I will get wet, solution: take an umbrella,
     context: [weather], taught_by: Anna}

people:
  - name: Tina
    pronoun: she
    start: cafe
    yaw: 90
    path:
      - {to: [12.5, -2.0], depart: 0.5, speed: 0.6}
      # She waits for a friend by the junction before leaving.
      - {to: exit, depart: 70, speed: 0.8, leaves: true}
    replies: ["Good idea, thanks!"]
  # A group chatting in the north corridor, between its middle and the junction.
  - {name: Ann, start: [8.6, 1.6], yaw: 90, stops_for_robot: false}
  - {name: Bob, start: [8.6, 3.4], yaw: -90, stops_for_robot: false}
  - {name: Cem, start: [9.4, 2.5], yaw: 180, stops_for_robot: false}

checks:
  - {timeline: failed, matches: 'blocked\(corridor_a,junction\)'}
  - {timeline: planned, matches: 'goto\(corridor_b\)'}
  - {said_to: Tina, matches: umbrella, within: 70}
  - {said_to: Tina, matches: "Rain Gear shop", within: 75}
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
