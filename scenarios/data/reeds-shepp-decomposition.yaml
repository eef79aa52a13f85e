# Reeds-Shepp Simple, decomposition tree: one parallel fibration from the 12-D root onto each car (3-D).
name: ReedsSheppSimple

obstacles:
  Floor: {type: floor, height: -0.255, width: 10}
  # Low blocks (0.2 tall, top at -0.155): only the wheels (bottom at -0.25) reach into them.
  BlockWest: {type: box, position: [-3, 1, -0.255], size: [4, 4, 0.2]}
  BlockEast: {type: box, position: [3, 1, -0.255], size: [4, 4, 0.2]}
  KerbEast: {type: box, position: [4.5, -3, -0.255], size: [1, 4, 0.2]}
  KerbWest: {type: box, position: [-4.5, -3, -0.255], size: [1, 4, 0.2]}
  KerbSouth: {type: box, position: [0, -5.5, -0.255], size: [10, 1, 0.2]}
  # Rails 2 long at y = -2.33 and -3.67 on each side split the bays above the southern kerb into
  # parking slots; cars 3 and 4 start in the lowest ones.
  RailEastNorth: {type: box, position: [3, -2.33, -0.255], size: [2, 0.1, 0.2]}
  RailEastSouth: {type: box, position: [3, -3.67, -0.255], size: [2, 0.1, 0.2]}
  RailWestNorth: {type: box, position: [-3, -2.33, -0.255], size: [2, 0.1, 0.2]}
  RailWestSouth: {type: box, position: [-3, -3.67, -0.255], size: [2, 0.1, 0.2]}

robots:
  Team: {name: MultiRobot, robots: [Car1, Car2, Car3, Car4], root: True}
  Car1: {name: MobileCar, lower_limits: [-5, -5], upper_limits: [5, 5]}
  Car2: {name: MobileCar, lower_limits: [-5, -5], upper_limits: [5, 5]}
  Car3: {name: MobileCar, lower_limits: [-5, -5], upper_limits: [5, 5]}
  Car4: {name: MobileCar, lower_limits: [-5, -5], upper_limits: [5, 5]}

projections:
  Decompose:
    name: ProjectionMultiRobot
    parent: Team
    children: [Car1, Car2, Car3, Car4]

problem:
  start:
    type: joint
    config: [-2, 4, 0, 2, 4, 3.14, -3, -4.25, 0, 3, -4.25, -3.14]
  goal:
    type: joint
    config: [1, -4, -1.57, -1, -4, -1.57, -2, 4, -3.14, 2, 4, 3.14]
    threshold: 0.5
