# The mall the robot lives in: a semantic map kept as data.
#
# It is read twice: rules/mall/planner.py turns it into ASP facts (location/1, conn/2, shop/1,
# sells/2, exit/1, threshold/2), and sim/scene.py places MuJoCo geoms and sites from it.
# Coordinates are metres on the floor plane; x grows to the east (towards the exit).
#
#      rain_gear_shop           clothes_shop
#            |                       |
#   entrance_hall --corridor_a-- junction --exit_hall-- exit
#            \---corridor_b--------/ |
#                                  cafe
#
# corridor_a and corridor_b are the two routes between the entrance hall and the junction,
# so a blocked corridor can be planned around.

name: Apprentice mall

locations:
  entrance_hall: {x: 0.0, y: 0.0, label: Entrance hall}
  rain_gear_shop: {x: 0.0, y: 6.5, label: Rain Gear shop}
  corridor_a: {x: 6.0, y: 2.5, label: north corridor}
  corridor_b: {x: 6.0, y: -3.5, label: south corridor}
  junction: {x: 12.0, y: 0.0, label: junction}
  clothes_shop: {x: 12.0, y: 6.5, label: Clothes shop}
  cafe: {x: 12.0, y: -6.5, label: Cafe}
  exit_hall: {x: 18.0, y: 0.0, label: exit hall}
  exit: {x: 22.0, y: 0.0, label: exit}

# Undirected walkable connections between locations.
connections:
  - [entrance_hall, rain_gear_shop]
  - [entrance_hall, corridor_a]
  - [entrance_hall, corridor_b]
  - [corridor_a, junction]
  - [corridor_b, junction]
  - [junction, clothes_shop]
  - [junction, cafe]
  - [junction, exit_hall]
  - [exit_hall, exit]

# Shops are locations; each lists the item nouns it sells and its floor colour in the scene.
shops:
  rain_gear_shop: {sells: [umbrella, raincoat, boots], rgba: [0.2, 0.45, 0.9, 1]}
  clothes_shop: {sells: [coat, scarf, gloves], rgba: [0.85, 0.45, 0.15, 1]}
  cafe: {sells: [water, coffee, sandwich], rgba: [0.3, 0.7, 0.3, 1]}

exit: exit

# Walls: [x1, y1, x2, y2] segments drawn as thin boxes (visual only: the social rules and the
# planner's map keep the robot away from them, so the physics needs no contacts).
walls:
  - [-4.0, -9.0, 25.0, -9.0]
  - [-4.0, 9.0, 25.0, 9.0]
  - [-4.0, -9.0, -4.0, 9.0]
  - [25.0, -9.0, 25.0, -2.0]
  - [25.0, 2.0, 25.0, 9.0]
  - [3.0, -1.2, 9.0, -1.2]
  - [3.0, 0.2, 9.0, 0.2]
  - [3.0, 4.5, 9.0, 4.5]
  - [3.0, -5.5, 9.0, -5.5]

# Hall's proxemic distances in metres (upper bounds of each zone; beyond social is public).
distances:
  intimate: 0.45
  personal: 1.2
  social: 3.6

crowd:
  near_radius: 4.0      # people closer than this to the robot count as "near"
  busy_above: 2         # more people near than this: move at the crowd speed
  crowded_above: 5      # more people near than this: the robot must not move

speed:
  normal: 1.0           # m/s
  crowd: 0.4            # m/s when busy
  turn: 1.5             # rad/s

perception:
  range: 16.0           # m; the robot's sensors together with the mall's cameras
  hearing: 6.0          # m; how far away the robot hears what people say
  facing_angle: 35      # degrees; a person within this angle of looking at the robot faces it
  walking_speed: 0.2    # m/s; slower than this is standing still
  heading_speed: 0.25   # m/s; closing in on a place faster than this is going there
