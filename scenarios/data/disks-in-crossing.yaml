# Disks in Crossing (overhead benchmark, paper Fig. "overhead" (a)).
# Two disks of radius 1.25 swap sides through a "+" of corridors 4.0 wide (inner faces at +-2.0),
# walled by 0.6 m thick, 2.5 m tall boxes. Boxes: centre + full size. Root only (no projections).
name: DisksInCrossing
world:
  gravity: [0, 0, 0]

obstacles:
  Floor:      {name: Floor, type: floor, height: -0.15, width: 20.0}
  WestNorth:  {name: WestNorth, type: box, position: [-6.9, 2.3, 1.25], size: [9.2, 0.6, 2.5]}
  WestSouth:  {name: WestSouth, type: box, position: [-6.9, -2.3, 1.25], size: [9.2, 0.6, 2.5]}
  WestEnd:    {name: WestEnd, type: box, position: [-11.5, 0.0, 1.25], size: [0.6, 5.2, 2.5]}
  EastNorth:  {name: EastNorth, type: box, position: [6.9, 2.3, 1.25], size: [9.2, 0.6, 2.5]}
  EastSouth:  {name: EastSouth, type: box, position: [6.9, -2.3, 1.25], size: [9.2, 0.6, 2.5]}
  EastEnd:    {name: EastEnd, type: box, position: [11.5, 0.0, 1.25], size: [0.6, 5.2, 2.5]}
  NorthWest:  {name: NorthWest, type: box, position: [-2.3, 6.9, 1.25], size: [0.6, 9.2, 2.5]}
  NorthEast:  {name: NorthEast, type: box, position: [2.3, 6.9, 1.25], size: [0.6, 9.2, 2.5]}
  NorthEnd:   {name: NorthEnd, type: box, position: [0.0, 11.5, 1.25], size: [5.2, 0.6, 2.5]}
  SouthWest:  {name: SouthWest, type: box, position: [-2.3, -6.9, 1.25], size: [0.6, 9.2, 2.5]}
  SouthEast:  {name: SouthEast, type: box, position: [2.3, -6.9, 1.25], size: [0.6, 9.2, 2.5]}
  SouthEnd:   {name: SouthEnd, type: box, position: [0.0, -11.5, 1.25], size: [5.2, 0.6, 2.5]}

robots:
  Disks:
    name: MultiRobot
    robots: [West, North]
    root: True
  West:
    name: DiskRobot
    radius: 1.25
    lower_limits: [-13.0, -13.0]
    upper_limits: [13.0, 13.0]
  North:
    name: DiskRobot
    radius: 1.25
    lower_limits: [-13.0, -13.0]
    upper_limits: [13.0, 13.0]

problem:
  start:
    type: joint
    config: [-8.0, 0.0, 0.0, 8.0]    # West disk in the west arm, North disk in the north arm
  goal:
    type: joint
    config: [8.0, 0.0, 0.0, -8.0]    # exact goal: east arm and south arm

planner_settings:
  RRT: {range: 1.0, goal_bias: 0.1}
  FibrationRrt: {range: 1.0, goal_bias: 0.1}
