# Visitor walks away: it rains and Ben hurries for the exit, too fast for the robot and without
# a glance at it. The robot tries to catch up, replans when he pulls away, drops the goal once he
# is out of the mall, and says politely why it gave up.
name: visitor walks away
map: ../mall.yaml
weather: rain
day: 1
duration: 45
robot: {at: entrance_hall, offset: [0.5, -0.3], yaw: 0}

knowledge:
  # Taught into the knowledge base before the run, as the rain conversation teaches it; the
  # rules compiled from it (rain + going out -> take an umbrella) drive the robot's goals.
  - {problem: it is raining, cause: I will get wet, solution: take an umbrella,
     context: [weather], taught_by: Anna}

people:
  - name: Ben
    pronoun: he
    start: corridor_b
    yaw: 30
    stops_for_robot: false
    path:
      - {to: junction, depart: 0.5, speed: 1.5}
      - {to: exit_hall, speed: 1.5}
      - {to: exit, speed: 1.5, leaves: true}
    replies: ["Sorry, no time!"]

checks:
  - {timeline: goal, matches: umbrella}
  - {timeline: dropped, matches: 'lost\("Ben"\)'}
  - {said: null, matches: "I could not reach Ben because he walked away"}
  - {not_said_to: Ben, matches: umbrella}
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
