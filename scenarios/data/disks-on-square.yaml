# Disks on Square (paper Fig. "overhead" (b)).
# Three large disks (radius 3.0) on a 20 x 20 square rotate their positions: each one moves to
# the spot diagonally across or straight across the square. Four 0.5 m thick, 2.5 m tall walls
# enclose the square, so the free square is +-9.75 for the disk centres' surroundings.
# Boxes: centre + full size. Root only (no projections). Exact goal (no threshold).
# Note: the original file is (mis)named "DisksInTee"; ours carries its proper name.
name: DisksOnSquare
world:
  gravity: [0, 0, 0]

obstacles:
  Floor:      {name: Floor, type: floor, height: -0.15, width: 20.0}
  SouthWall:  {name: SouthWall, type: box, position: [0.0, -10.0, 1.25], size: [20.0, 0.5, 2.5]}
  NorthWall:  {name: NorthWall, type: box, position: [0.0, 10.0, 1.25], size: [20.0, 0.5, 2.5]}
  EastWall:   {name: EastWall, type: box, position: [10.0, 0.0, 1.25], size: [0.5, 20.0, 2.5]}
  WestWall:   {name: WestWall, type: box, position: [-10.0, 0.0, 1.25], size: [0.5, 20.0, 2.5]}

robots:
  Disks:
    name: MultiRobot
    robots: [SouthWest, North, SouthEast]
    root: True
  SouthWest:
    name: DiskRobot
    radius: 3.0
    lower_limits: [-10.0, -10.0]
    upper_limits: [10.0, 10.0]
  North:
    name: DiskRobot
    radius: 3.0
    lower_limits: [-10.0, -10.0]
    upper_limits: [10.0, 10.0]
  SouthEast:
    name: DiskRobot
    radius: 3.0
    lower_limits: [-10.0, -10.0]
    upper_limits: [10.0, 10.0]

problem:
  start:
    type: joint
    config: [-5.0, -5.0, 0.0, 5.0, 5.0, -5.0]    # south-west corner, north middle, south-east corner
  goal:
    type: joint
    config: [5.0, 5.0, 0.0, -5.0, -5.0, 5.0]     # exact goal: each disk mirrored through the centre

planner_settings:
  RRT: {range: 1.0, goal_bias: 0.1}
  FibrationRrt: {range: 1.0, goal_bias: 0.1}
