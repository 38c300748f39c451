# Benchmark scene for bench/bench_sim.py: a rainy mall with ten people walking loops through
# the halls and corridors, so the robot keeps perceiving, choosing goals, planning and moving.
# (In a subfolder so the test suite's scenario list does not pick it up.)
name: ten people (benchmark)
map: ../../mall.yaml
weather: rain
duration: 120
robot: {at: junction, offset: [-1.0, -1.5], yaw: 90}
knowledge:
  - {problem: it is raining, cause: I will get wet, solution: take an umbrella,
     context: [weather], taught_by: Anna}
people:
  - {name: P1, start: entrance_hall, loop: true, path: [{to: corridor_a}, {to: junction}, {to: exit_hall}, {to: junction}, {to: corridor_b}, {to: entrance_hall}]}
  - {name: P2, start: cafe, loop: true, path: [{to: junction}, {to: exit_hall}, {to: junction}, {to: cafe}]}
  - {name: P3, start: clothes_shop, loop: true, path: [{to: junction}, {to: exit_hall, speed: 1.0}, {to: junction}, {to: clothes_shop}]}
  - {name: P4, start: rain_gear_shop, loop: true, path: [{to: entrance_hall}, {to: rain_gear_shop}]}
  - {name: P5, start: corridor_b, loop: true, path: [{to: junction, speed: 0.6}, {to: corridor_b, speed: 0.6}]}
  - {name: P6, start: exit_hall, loop: true, path: [{to: junction}, {to: corridor_a}, {to: junction}, {to: exit_hall}]}
  - {name: P7, start: [3.0, 6.0], loop: true, path: [{to: [-2.0, 6.0], speed: 0.5}, {to: [3.0, 6.0], speed: 0.5}]}
  - {name: P8, start: [15.0, -5.0], loop: true, path: [{to: [15.0, 5.0], speed: 0.7}, {to: [15.0, -5.0], speed: 0.7}]}
  - {name: P9, start: [20.0, 4.0], stops_for_robot: false, loop: true, path: [{to: [20.0, -4.0], speed: 0.4}, {to: [20.0, 4.0], speed: 0.4}]}
  - {name: P10, start: cafe, loop: true, path: [{to: [9.0, -7.0], speed: 0.5}, {to: cafe, speed: 0.5}]}
checks:
  - {never_entered_zone: personal}
  - {did_not_move_while_crowded: true}
