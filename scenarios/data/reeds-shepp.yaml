# Reeds-Shepp Simple: four cars (MobileCar: chassis, spoiler, four wheels) that drive only on
# Reeds-Shepp curves of turning radius 1, forwards or backwards, in a 10 x 10 yard with low blocks.
# Cars 1 and 2 start facing each other at y = +4 and end side by side at y = -4 pointing south;
# cars 3 and 4 start parked at y = -4.25 and end at the first two cars' start positions, facing west.
# Config triples (x, y, yaw) go to Car1..Car4. Goal: L-infinity ball of 0.5 (each car within a
# curve of length 0.5 of its goal). Root only; see the -decomposition and -prioritization variants.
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

problem:
  start:
    type: joint
    config: [-2, 4, 0, 2, 4, 3.14, -3, -4.25, 0, 3, -4.25, -3.14]
  goal:
    type: joint
    config: [1, -4, -1.57, -1, -4, -1.57, -2, 4, -3.14, 2, 4, 3.14]
    threshold: 0.5
